#include "MainWindow.h"

#include <Eigen/Geometry>
#include <QCloseEvent>
#include <QDockWidget>
#include <QFileInfo>
#include <QGuiApplication>
#include <QLabel>
#include <QMessageBox>
#include <QMimeData>
#include <QScrollArea>
#include <QSettings>
#include <QShowEvent>
#include <QStatusBar>
#include <QTimer>
#include <QUndoStack>

#include "Autosave.h"
#include "EditController.h"
#include "FileController.h"
#include "HandLink.h"
#include "QualityTools.h"
#include "document/GraspDocument.h"
#include "document/ViewportBinding.h"
#include "hand/HandPanel.h"
#include "hand/LinkBanner.h"
#include "panels/ClassroomPanel.h"
#include "panels/ComparisonsView.h"
#include "panels/Format.h"
#include "panels/JointsPanel.h"
#include "panels/MatricesView.h"
#include "panels/ParametersPanel.h"
#include "panels/PlotsPanel.h"
#include "panels/ResultsPanel.h"
#include "panels/SolutionHistory.h"
#include "qualityview/QualityPanel.h"
#include "viewport/Viewport.h"

namespace trigrasp::app {

MainWindow::MainWindow(widgets::GraspDocument* document, QWidget* parent,
                       const QString& recoveryFolder)
    : QMainWindow(parent),
      document_(document),
      viewport_(new widgets::Viewport(this)),
      stack_(new QUndoStack(this)),
      edits_(new EditController(document, stack_, this)),
      files_(new FileController(document, stack_, this, this)),
      autosave_(new Autosave(document, files_,
                             recoveryFolder.isEmpty() ? Autosave::defaultFolder() : recoveryFolder,
                             this)),
      history_(new widgets::SolutionHistory(5000, this)) {
    setCentralWidget(viewport_);
    setAcceptDrops(true);
    buildDocks();
    buildMenus();
    qualityTools_ = new QualityTools(this);
    connectDocument();
    connectViewport();
    resize(1280, 800);
    restoreSettings();
    viewport_->showSceneView(document_->scene().camera);
    // Saved scenes keep the view the user left (the scene's camera).
    files_->setCameraSource([this] { return viewport_->camera().saved(); });
    if (document_->hasSolution() && history_->samples().empty())
        history_->append(document_->solution());
    refreshPanels();
    refreshTitle();
    // The application's own recovery folder: offer a crashed session's work once the window is up.
    if (recoveryFolder.isEmpty() && autosave_->hasRecovery())
        QTimer::singleShot(0, this, &MainWindow::offerRecovery);
}

MainWindow::~MainWindow() {
    // The undo stack, a child, says it is clean again as it goes; the title
    // is not to be refreshed by a window whose destructor has run.
    disconnect(files_, nullptr, this, nullptr);
}

bool MainWindow::platformCanShowWindow() {
    const QString platform = QGuiApplication::platformName();
    return platform != QLatin1String("offscreen") && platform != QLatin1String("minimal");
}

void MainWindow::buildDocks() {
    auto dock = [this](QWidget* w, const QString& title, const char* name,
                       Qt::DockWidgetArea area) {
        auto* d = new QDockWidget(title, this);
        d->setObjectName(QString::fromLatin1(name));
        d->setWidget(w);
        addDockWidget(area, d);
        return d;
    };
    parameters_ = new widgets::ParametersPanel;
    results_ = new widgets::ResultsPanel;
    matrices_ = new widgets::MatricesView;
    plots_ = new widgets::PlotsPanel(history_);
    classroom_ = new widgets::ClassroomPanel;
    comparisons_ = new widgets::ComparisonsView;
    classroom_->addPage(comparisons_, tr("Comparisons"));
    paramsDock_ = dock(parameters_, tr("Parameters"), "parametersDock", Qt::LeftDockWidgetArea);
    resultsDock_ = dock(results_, tr("Results"), "resultsDock", Qt::RightDockWidgetArea);
    matricesDock_ = dock(matrices_, tr("Matrices"), "matricesDock", Qt::RightDockWidgetArea);
    plotsDock_ = dock(plots_, tr("Plots"), "plotsDock", Qt::BottomDockWidgetArea);
    classroomDock_ = dock(classroom_, tr("Classroom"), "classroomDock", Qt::BottomDockWidgetArea);
    hand_ = new widgets::HandPanel;
    // Scrolled: its form is 407 px tall, and as a tab of the right column it
    // kept the window from being shorter than 807 px (more in projector mode).
    auto* handScroll = new QScrollArea;
    handScroll->setWidget(hand_);
    handScroll->setWidgetResizable(true);
    handScroll->setFrameShape(QFrame::NoFrame);
    handDock_ = dock(handScroll, tr("Hand"), "handDock", Qt::RightDockWidgetArea);
    buildHandLink();
    joints_ = new widgets::JointsPanel;
    jointsDock_ = dock(joints_, tr("Joints"), "jointsDock", Qt::RightDockWidgetArea);
    quality_ = new widgets::QualityPanel;
    quality_->setDocument(document_);
    auto* qualityScroll = new QScrollArea;  // as the Hand panel: its form is tall
    qualityScroll->setWidget(quality_);
    qualityScroll->setWidgetResizable(true);
    qualityScroll->setFrameShape(QFrame::NoFrame);
    qualityDock_ = dock(qualityScroll, tr("Quality"), "qualityDock", Qt::RightDockWidgetArea);
    tabifyDockWidget(resultsDock_, qualityDock_);
    tabifyDockWidget(qualityDock_, matricesDock_);
    tabifyDockWidget(matricesDock_, handDock_);
    tabifyDockWidget(handDock_, jointsDock_);
    tabifyDockWidget(plotsDock_, classroomDock_);
    resultsDock_->raise();
    plotsDock_->raise();
}

void MainWindow::buildHandLink() {
    handLink_ = new HandLink(document_, hand_, this);
    // A lost link is said over the view and in the status bar, not only in its dock.
    auto* banner = new widgets::LinkBanner(viewport_);
    connect(hand_, &widgets::HandPanel::alarmChanged, banner, &widgets::LinkBanner::showAlarm);
    statusHand_ = new QLabel(this);
    statusHand_->setObjectName("statusHand");
    statusHand_->setStyleSheet(
        QStringLiteral("QLabel#statusHand { color: #c62828; font-weight: bold; }"));
    statusHand_->hide();
    statusBar()->addPermanentWidget(statusHand_);
    connect(hand_, &widgets::HandPanel::alarmChanged, this, [this](const QString& text) {
        statusHand_->setText(text);
        statusHand_->setVisible(!text.isEmpty());
    });
}

void MainWindow::showHandDock() {
    handDock_->show();
    handDock_->raise();
}

void MainWindow::showEvent(QShowEvent* e) {
    QMainWindow::showEvent(e);
    // Without a saved layout, size the docks once the window has its real
    // size (after the event loop has run once, so a resize right after show
    // counts too).
    if (!layoutRestored_) {
        layoutRestored_ = true;  // once
        QTimer::singleShot(0, this, &MainWindow::applyDefaultLayout);
    }
}

void MainWindow::applyDefaultLayout() {
    // The view is what the window is for. The plots appear once there is a
    // drag to plot (two nearly empty charts took the lower half), the
    // classroom in classroom mode, where the step text gets a third of the
    // height. The side columns keep the width their forms ask for.
    if (!classroomMode_ && !classroom_->projectorMode()) {
        classroomDock_->hide();
        if (history_->samples().size() < 2) {
            plotsDock_->hide();
            connect(history_, &widgets::SolutionHistory::changed, this,
                    &MainWindow::showPlotsOnceThereIsADrag);
        }
    }
    resizeDocks({plotsDock_}, {height() / (classroomMode_ ? 3 : 4)}, Qt::Vertical);
}

void MainWindow::showPlotsOnceThereIsADrag() {
    if (history_->samples().size() < 2) return;
    disconnect(history_, &widgets::SolutionHistory::changed, this,
               &MainWindow::showPlotsOnceThereIsADrag);
    if (!hiddenForProjector_.empty()) {  // projector mode: the plots come with the other docks
        hiddenForProjector_.push_back(plotsDock_);
        return;
    }
    plotsDock_->show();
    plotsDock_->raise();
    resizeDocks({plotsDock_}, {height() / 4}, Qt::Vertical);
}

void MainWindow::connectDocument() {
    using widgets::GraspDocument;
    connect(document_, &GraspDocument::solutionChanged, this, [this] {
        if (document_->hasSolution()) history_->append(document_->solution());
        refreshPanels();
    });
    connect(document_, &GraspDocument::graspRebuilt, this, [this] { showParameters(); });
    connect(document_, &GraspDocument::sceneReplaced, this, [this] {
        history_->clear();
        // The plots start at the grasp as it stands, not empty.
        if (document_->hasSolution()) history_->append(document_->solution());
        showParameters();
        viewport_->showSceneView(document_->scene().camera);
    });
    connect(parameters_, &widgets::ParametersPanel::sceneEdited, edits_,
            &EditController::applyScene);
    connect(parameters_, &widgets::ParametersPanel::unitEdited, edits_,
            &EditController::setUnitScale);
    // A unit change makes the object up to 1000 times larger or smaller: framed again.
    connect(document_, &GraspDocument::objectResized, viewport_, &widgets::Viewport::frameAll);
    // "units: cm, guessed from the size" is stale once the unit is set.
    connect(document_, &GraspDocument::objectResized, statusBar(), &QStatusBar::clearMessage);
    connect(edits_, &EditController::editRefused, this, [this](const QString& reason) {
        showParameters();  // the panels show the document as it stayed
        statusBar()->showMessage(reason, 10000);
    });
    connect(parameters_, &widgets::ParametersPanel::viewOptionsEdited, document_,
            &GraspDocument::setViewOptions);
    connect(classroom_, &widgets::ClassroomPanel::highlightRequested, this,
            [this](const widgets::ViewOptions& o) {
                // The user's own options, given back when the classroom is left.
                if (!optionsBeforeHighlight_)
                    optionsBeforeHighlight_ = document_->viewState().options;
                showHighlight(o);
            });
    connect(classroomDock_, &QDockWidget::visibilityChanged, this, [this](bool shown) {
        if (!shown && optionsBeforeHighlight_) {
            // The steps' views end with the classroom (cones and forces stayed hidden).
            const widgets::ViewOptions own = *optionsBeforeHighlight_;
            optionsBeforeHighlight_.reset();
            showHighlight(own);
        } else if (shown) {
            // In the classroom its step's view, from the start too (every
            // force was drawn until a step was clicked).
            classroom_->setCurrentStep(classroom_->currentStep());
        }
    });
    connect(classroom_, &widgets::ClassroomPanel::projectorModeChanged, this,
            &MainWindow::setProjectorMode);
    connect(files_, &FileController::fileChanged, this, &MainWindow::refreshTitle);
    showParameters();
    parameters_->showViewOptions(document_->viewState().options);
}

void MainWindow::connectViewport() {
    // The view's wiring is the tests' (widgets::ViewportBinding); every edit goes through the undo
    // stack.
    binding_ = new widgets::ViewportBinding(viewport_, document_, edits_, this);
    connect(binding_, &widgets::ViewportBinding::pickMissed, this,
            [this] { statusBar()->showMessage(tr("No surface under the cursor"), 3000); });
    connect(viewport_, &widgets::Viewport::glInitFailed, this, [this](const QString& reason) {
        QMessageBox::critical(this, tr("OpenGL"), tr("The 3D view cannot start: %1").arg(reason));
    });
}

void MainWindow::refreshPanels() {
    results_->showDocument(document_);
    joints_->showDocument(document_);
    matrices_->showDocument(document_);
    classroom_->showDocument(document_);
    comparisons_->showDocument(document_);
    showSolutionInStatus();
}

void MainWindow::refreshTitle() {
    const QString name = files_->currentPath().isEmpty()
                             ? tr("Untitled")
                             : QFileInfo(files_->currentPath()).fileName();
    setWindowTitle(tr("%1[*] \u2014 TriGrasp").arg(name));
    setWindowModified(files_->isModified());
}

bool MainWindow::openScene(const QString& path) {
    QString error;
    if (!files_->open(path, &error)) {
        if (!error.isEmpty())
            QMessageBox::warning(this, tr("Cannot open"),
                                 tr("%1 could not be opened:\n%2").arg(path, error));
        return false;
    }
    showOpenNotes(path, files_->lastUnitGuess(), files_->lastOpenWarnings());
    return true;
}

void MainWindow::showOpenFailure(const QString& path, const QString& error) {
    const QString text = tr("%1 could not be opened:\n%2").arg(path, error);
    statusBar()->showMessage(QString(text).replace(QLatin1Char('\n'), QLatin1Char(' ')));
    // Said in a window that does not wait (as showOpenNotes): the main window is usable behind it.
    auto* box =
        new QMessageBox(QMessageBox::Warning, tr("Cannot open"), text, QMessageBox::Ok, this);
    box->setObjectName(QStringLiteral("openFailed"));
    box->setAttribute(Qt::WA_DeleteOnClose);
    box->open();
}

void MainWindow::showOpenNotes(const QString& path, const QString& unitGuess,
                               const QStringList& warnings) {
    QStringList notes = warnings;
    if (!unitGuess.isEmpty()) notes.prepend(unitGuess);
    if (notes.isEmpty()) return;
    const QString name = QFileInfo(path).fileName();
    //: %1 a file name, %2 what was noticed while opening it
    statusBar()->showMessage(tr("Opened %1: %2").arg(name, notes.join(QStringLiteral("; "))),
                             20000);
    if (warnings.isEmpty()) return;
    // Warnings are about the numbers shown (an open surface has no true
    // volume or mass): said in a window that does not wait, so that nothing
    // (a test, a script) is held up by it.
    auto* box =
        new QMessageBox(QMessageBox::Warning, tr("Opened with warnings"),
                        tr("%1 was opened, with these warnings:").arg(name), QMessageBox::Ok, this);
    box->setObjectName(QStringLiteral("openWarnings"));
    box->setInformativeText(warnings.join(QLatin1Char('\n')));
    box->setAttribute(Qt::WA_DeleteOnClose);
    box->open();
}

// A permanent label, not a status message: a menu's status tips cleared the
// message, and the headline number was gone until the next solve.
void MainWindow::showSolutionInStatus() {
    if (!statusSolution_) {
        statusSolution_ = new QLabel(this);
        statusSolution_->setObjectName("statusSolution");
        statusBar()->addWidget(statusSolution_, 1);
    }
    if (!document_->hasSolution()) {
        statusSolution_->setText(document_->graspError());
        return;
    }
    const auto& s = document_->solution();
    //: k is the squeeze in newtons
    const QString k = widgets::formatNumber(s.k, widgets::GraspDocument::forceDecimals(s));
    statusSolution_->setText(
        s.feasible ? tr("k = %1 N, feasible").arg(k)
                   : tr("k = %1 N, not feasible: %2").arg(k, document_->failureText()));
}

void MainWindow::showHighlight(const widgets::ViewOptions& o) {
    widgets::ViewOptions merged = document_->viewState().options;
    merged.cones = o.cones;
    merged.manipulationForces = o.manipulationForces;
    merged.internalForces = o.internalForces;
    merged.finalForces = o.finalForces;
    merged.basis = o.basis;
    merged.screwAxis = o.screwAxis;
    document_->setViewOptions(merged);
    parameters_->showViewOptions(merged);
}

void MainWindow::showParameters() {
    parameters_->showComputed(document_->massProperties());
    const scene::MeshPtr& mesh = document_->mesh();
    parameters_->showObjectSize(mesh ? Eigen::Vector3d(mesh->boundsMax - mesh->boundsMin)
                                     : Eigen::Vector3d::Zero());
    parameters_->showScene(document_->scene());
}

void MainWindow::setClassroomMode(bool on) {
    classroomMode_ = on;
    classroomDock_->setVisible(on);
    if (on) classroomDock_->raise();
}

void MainWindow::setProjectorMode(bool on) {
    // The layout as it is, before the large font changes it.
    if (on && hiddenForProjector_.empty()) {
        layoutBeforeProjector_ = saveState();
        looksBeforeProjector_.take(this);
    }
    setStyleSheet(on ? widgets::ClassroomPanel::projectorStyleSheet() : QString());
    if (!on) looksBeforeProjector_.restore();    // the hidden docks and the headers too
    document_->setOverlayScale(on ? 2.0 : 1.0);  // the view's legend and banner too
    // A projector shows the view and the lesson. In the large font the work
    // docks would make the window far wider than a 1024x768 projector, so
    // they step aside while the mode is on and come back when it is off (the
    // Results and Plots tabs in front).
    if (on && hiddenForProjector_.empty()) {
        for (QDockWidget* d : {paramsDock_, resultsDock_, qualityDock_, matricesDock_, handDock_,
                               jointsDock_, plotsDock_})
            if (!d->isHidden()) {
                hiddenForProjector_.push_back(d);
                d->hide();
            }
        // The view and the current step side by side: the classroom beside
        // the view, not under it (restoreState puts it back).
        addDockWidget(Qt::RightDockWidgetArea, classroomDock_);
        classroomDock_->show();
        classroomDock_->raise();
        QTimer::singleShot(0, this, [this] {
            if (!hiddenForProjector_.empty())
                resizeDocks({classroomDock_}, {width() / 2}, Qt::Horizontal);
        });
    } else if (!on) {
        restoreProjectorDocks();
    }
    QSettings().setValue("prefs/projectorMode", on);
}

void MainWindow::closeEvent(QCloseEvent* e) {
    if (!maybeSave()) {
        e->ignore();
        return;
    }
    saveSettings();
    autosave_->discard();
    e->accept();
}

void MainWindow::dragEnterEvent(QDragEnterEvent* e) {
    if (e->mimeData()->hasUrls() && e->mimeData()->urls().front().isLocalFile())
        e->acceptProposedAction();
}

void MainWindow::dropEvent(QDropEvent* e) {
    const QList<QUrl> urls = e->mimeData()->urls();
    if (urls.isEmpty() || !urls.front().isLocalFile()) return;
    e->acceptProposedAction();
    if (maybeSave()) openScene(urls.front().toLocalFile());
}

void MainWindow::restoreSettings() {
    QSettings s;
    restoreGeometry(s.value("window/geometry").toByteArray());
    layoutRestored_ = restoreState(s.value("window/state").toByteArray());
    autosave_->setIntervalSeconds(s.value("prefs/autosaveSeconds", 30).toInt());
    if (s.value("prefs/projectorMode", false).toBool()) classroom_->setProjectorMode(true);
}

void MainWindow::restoreProjectorDocks() {
    for (QDockWidget* d : hiddenForProjector_) d->show();
    hiddenForProjector_.clear();
    // The layout as it was, dock sizes included: shown again, the parameters
    // dock came back 480 px wide instead of 340 and the view lost the
    // difference. Once the shown docks are polished in the normal font (a
    // hidden widget takes its style when shown), or their large-font least
    // widths hold the docks wide.
    if (layoutBeforeProjector_.isEmpty()) return;
    QTimer::singleShot(0, this, [this, state = layoutBeforeProjector_] {
        if (layoutBeforeProjector_ != state || !hiddenForProjector_.empty())
            return;  // the mode is back on
        restoreState(state);
        layoutBeforeProjector_.clear();
    });
}

void MainWindow::saveSettings() {
    QSettings s;
    // The layout is saved with the work docks in place: projector mode hides
    // them only while it is on, and it is itself a saved preference.
    s.setValue("window/geometry", saveGeometry());
    s.setValue("window/state",
               layoutBeforeProjector_.isEmpty() ? saveState() : layoutBeforeProjector_);
}

}  // namespace trigrasp::app
