// MainWindow's menus, tool bars and the file and export actions behind them.
#include <QActionGroup>
#include <QApplication>
#include <QDir>
#include <QDockWidget>
#include <QFileDialog>
#include <QFileInfo>
#include <QInputDialog>
#include <QJsonDocument>
#include <QJsonObject>
#include <QMenuBar>
#include <QMessageBox>
#include <QSettings>
#include <QStandardPaths>
#include <QStatusBar>
#include <QTabWidget>
#include <QToolBar>
#include <QUndoStack>
#include <functional>
#include <vector>

#include "AssetsDir.h"
#include "Autosave.h"
#include "EditController.h"
#include "FileController.h"
#include "Language.h"
#include "MainWindow.h"
#include "RecentFiles.h"
#include "document/GraspDocument.h"
#include "panels/ClassroomPanel.h"
#include "panels/ComparisonsView.h"
#include "panels/HandReport.h"
#include "panels/ParametersPanel.h"
#include "panels/PlotsPanel.h"
#include "panels/SolutionExport.h"
#include "panels/SolutionHistory.h"
#include "scene/MeshLoader.h"
#include "scene/SceneIO.h"
#include "viewport/Viewport.h"

namespace trigrasp::app {
namespace {

// Texts that are set once when the menus are built and again on every
// QEvent::LanguageChange the window receives (see Language).
class Retranslator : public QObject {
public:
    static constexpr auto kName = "trigraspRetranslator";
    explicit Retranslator(QWidget* window) : QObject(window) {
        setObjectName(QLatin1String(kName));
        window->installEventFilter(this);
    }
    void add(std::function<void()> apply) {
        apply();
        texts_.push_back(std::move(apply));
    }
    bool eventFilter(QObject* watched, QEvent* e) override {
        if (watched == parent() && e->type() == QEvent::LanguageChange)
            for (const auto& apply : texts_) apply();
        return QObject::eventFilter(watched, e);
    }

private:
    std::vector<std::function<void()>> texts_;
};

/// The platform's keys for a standard action, or FALLBACK where it has none
/// (Save As and Full Screen have none outside GNOME and KDE: the user guide's
/// Ctrl+Shift+S did nothing on a plain X11 desktop).
QList<QKeySequence> standardOr(QKeySequence::StandardKey key, const QKeySequence& fallback) {
    const QList<QKeySequence> keys = QKeySequence::keyBindings(key);
    return keys.isEmpty() ? QList<QKeySequence>{fallback} : keys;
}

/// "*.3mf *.obj ...": every extension the mesh loader reads (3MF was missing from a list typed in).
QString meshPatterns() {
    QStringList out;
    for (const std::string& ext : scene::supportedMeshExtensions())
        out << QStringLiteral("*.") + QString::fromStdString(ext);
    return out.join(QLatin1Char(' '));
}

Retranslator* retranslator(QWidget* window) {
    // No Q_OBJECT here, so find it by name: findChild<Retranslator*> would match any QObject.
    auto* r =
        window->findChild<QObject*>(QLatin1String(Retranslator::kName), Qt::FindDirectChildrenOnly);
    return r ? static_cast<Retranslator*>(r) : new Retranslator(window);
}

template <class F>
QAction* named(QWidget* window, QAction* a, F text) {
    retranslator(window)->add([a, text] { a->setText(text()); });
    return a;
}

template <class F>
QMenu* named(QWidget* window, QMenu* m, F text) {
    retranslator(window)->add([m, text] { m->setTitle(text()); });
    return m;
}

}  // namespace

void MainWindow::buildMenus() {
    Language::instance().restore();
    buildFileMenu();
    QMenu* edit = named(this, menuBar()->addMenu(QString()), [] { return tr("&Edit"); });
    edit->setObjectName("editMenu");
    // Plain actions rather than QUndoStack's, whose prefix cannot be retranslated.
    auto* undo = new QAction(this);
    auto* redo = new QAction(this);
    undo->setShortcut(QKeySequence::Undo);
    redo->setShortcut(QKeySequence::Redo);
    //: %1 names the edit to undo ("Move the object"); it may be empty
    const auto undoText = [this] {
        return stack_->undoText().isEmpty() ? tr("&Undo") : tr("&Undo %1").arg(stack_->undoText());
    };
    //: %1 names the edit to redo; it may be empty
    const auto redoText = [this] {
        return stack_->redoText().isEmpty() ? tr("&Redo") : tr("&Redo %1").arg(stack_->redoText());
    };
    // The history first, so that the Undo and Redo texts below name its commands in the new
    // language.
    retranslator(this)->add([this] { edits_->retranslate(); });
    // The tool bar's buttons keep one short label, so they never move under
    // the mouse ("Undo Clear contacts" pushed the mode buttons 190 pixels
    // aside); the edit's name is in their tooltip and in the Edit menu.
    auto* undoButton = new QAction(this);
    auto* redoButton = new QAction(this);
    undoButton->setObjectName("undoToolAction");
    redoButton->setObjectName("redoToolAction");
    for (QAction* a : {undo, undoButton}) {
        connect(a, &QAction::triggered, stack_, &QUndoStack::undo);
        connect(stack_, &QUndoStack::canUndoChanged, a, &QAction::setEnabled);
        a->setEnabled(stack_->canUndo());
    }
    for (QAction* a : {redo, redoButton}) {
        connect(a, &QAction::triggered, stack_, &QUndoStack::redo);
        connect(stack_, &QUndoStack::canRedoChanged, a, &QAction::setEnabled);
        a->setEnabled(stack_->canRedo());
    }
    const auto refresh = [undo, redo, undoButton, redoButton, undoText, redoText] {
        undo->setText(undoText());
        redo->setText(redoText());
        //: the Undo tool bar button; its tooltip names the edit
        undoButton->setText(tr("Undo"));
        //: the Redo tool bar button; its tooltip names the edit
        redoButton->setText(tr("Redo"));
        undoButton->setToolTip(QString(undoText()).remove(QLatin1Char('&')));
        redoButton->setToolTip(QString(redoText()).remove(QLatin1Char('&')));
    };
    retranslator(this)->add(refresh);
    connect(stack_, &QUndoStack::indexChanged, this, refresh);
    connect(stack_, &QUndoStack::cleanChanged, this, refresh);
    edit->addAction(undo);
    edit->addAction(redo);
    edit->addSeparator();
    named(this, edit->addAction(QString(), edits_, &EditController::clearContacts),
          [] { return tr("&Clear Contacts"); });
    named(this,
          edit->addAction(QString(), this,
                          [this] {
                              bool ok = false;
                              QString error;
                              edits_->record([] { return tr("Place contacts automatically"); },
                                             [&] { ok = document_->autoPlaceContacts(&error); });
                              if (!ok)
                                  statusBar()->showMessage(
                                      tr("Automatic placement failed: %1").arg(error));
                          }),
          [] { return tr("Place Contacts &Automatically"); })
        ->setShortcut(Qt::CTRL | Qt::Key_K);
    named(this, edit->addAction(QString(), edits_, &EditController::resetPose), [] {
        return tr("Reset Object &Pose");
    })->setShortcut(Qt::CTRL | Qt::Key_R);
    edit->addSeparator();
    named(this,
          edit->addAction(QString(), this,
                          [this] {
                              bool ok = false;
                              //: seconds between two autosaves; 0 turns autosave off
                              const int s = QInputDialog::getInt(
                                  this, tr("Autosave"), tr("Seconds between autosaves (0: off):"),
                                  autosave_->intervalSeconds(), 0, 3600, 5, &ok);
                              if (!ok) return;
                              autosave_->setIntervalSeconds(s);
                              QSettings().setValue("prefs/autosaveSeconds", s);
                          }),
          [] { return tr("Auto&save Interval\u2026"); });

    QMenu* view = named(this, menuBar()->addMenu(QString()), [] { return tr("&View"); });
    view->setObjectName("viewMenu");
    named(this, view->addAction(QString(), viewport_, &widgets::Viewport::frameAll), [] {
        return tr("&Frame All");
    })->setShortcut(Qt::Key_F);
    QAction* full = named(
        this,
        view->addAction(QString(), this, [this](bool on) { on ? showFullScreen() : showNormal(); }),
        [] { return tr("F&ull Screen"); });
    full->setCheckable(true);
    full->setShortcuts(standardOr(QKeySequence::FullScreen, QKeySequence(Qt::Key_F11)));
    QAction* projector = named(
        this, view->addAction(QString(), classroom_, &widgets::ClassroomPanel::setProjectorMode),
        [] { return tr("&Projector Mode"); });
    projector->setCheckable(true);
    connect(classroom_, &widgets::ClassroomPanel::projectorModeChanged, projector,
            &QAction::setChecked);
    // The legend collapses to its first line (k) and opens again; the same
    // flag as Parameters > Display > Legend explanations.
    QAction* legend = named(this,
                            view->addAction(QString(), this,
                                            [this](bool on) {
                                                widgets::ViewOptions o =
                                                    document_->viewState().options;
                                                o.legendDetails = on;
                                                document_->setViewOptions(o);
                                                parameters_->showViewOptions(o);
                                            }),
                            [] { return tr("&Legend Explanations"); });
    legend->setObjectName("legendAction");
    legend->setCheckable(true);
    legend->setChecked(document_->viewState().options.legendDetails);
    legend->setShortcut(Qt::Key_L);
    connect(parameters_, &widgets::ParametersPanel::viewOptionsEdited, legend,
            [legend](const widgets::ViewOptions& o) { legend->setChecked(o.legendDetails); });
    view->addSeparator();
    for (QDockWidget* d : findChildren<QDockWidget*>()) view->addAction(d->toggleViewAction());
    menuBar()->addMenu(Language::instance().createMenu(this));
    QMenu* help = named(this, menuBar()->addMenu(QString()), [] { return tr("&Help"); });
    help->setObjectName("helpMenu");
    named(this, help->addAction(QString(), this, &MainWindow::showAbout),
          [] { return tr("&About TriGrasp"); });
    named(this, help->addAction(QString(), qApp, &QApplication::aboutQt),
          [] { return tr("About &Qt"); });

    QToolBar* files = addToolBar(QString());
    files->setObjectName("fileToolBar");
    files->addAction(undoButton);
    files->addAction(redoButton);
    QToolBar* modes = addToolBar(QString());
    modes->setObjectName("interactionToolBar");
    auto* group = new QActionGroup(this);
    using TextFn = QString (*)();
    const std::pair<TextFn, widgets::Viewport::Mode> entries[] = {
        {[] { return tr("Camera"); }, widgets::Viewport::Mode::Camera},
        {[] { return tr("Move Object"); }, widgets::Viewport::Mode::MoveObject},
        {[] { return tr("Rotate Object"); }, widgets::Viewport::Mode::RotateObject},
        //: drag the scene's hand by its base (Shift: turn it)
        {[] { return tr("Move Hand"); }, widgets::Viewport::Mode::MoveHand},
        {[] { return tr("Place Contacts"); }, widgets::Viewport::Mode::PlaceContacts}};
    for (const auto& [label, mode] : entries) {
        QAction* a = named(
            this,
            modes->addAction(QString(), viewport_, [this, m = mode] { viewport_->setMode(m); }),
            label);
        a->setCheckable(true);
        a->setChecked(mode == viewport_->mode());
        group->addAction(a);
    }
    // What MainWindow itself shows: dock and tool bar titles, the window title, the status line.
    retranslator(this)->add([this, files, modes] {
        files->setWindowTitle(tr("File"));
        modes->setWindowTitle(tr("Interaction"));
        const std::pair<const char*, QString> docks[] = {
            {"parametersDock", tr("Parameters")}, {"resultsDock", tr("Results")},
            {"matricesDock", tr("Matrices")},     {"plotsDock", tr("Plots")},
            {"classroomDock", tr("Classroom")},   {"handDock", tr("Hand")},
            {"jointsDock", tr("Joints")},         {"qualityDock", tr("Quality")}};
        for (const auto& [name, title] : docks)
            if (auto* d = findChild<QDockWidget*>(QString::fromLatin1(name)))
                d->setWindowTitle(title);
        if (auto* tabs = classroom_->findChild<QTabWidget*>())
            if (const int i = tabs->indexOf(comparisons_); i >= 0)
                tabs->setTabText(i, tr("Comparisons"));
        refreshTitle();
        refreshPanels();
        document_->retranslate();  // the view's legend, in the new language and locale
    });
}

void MainWindow::buildFileMenu() {
    QMenu* file = named(this, menuBar()->addMenu(QString()), [] { return tr("&File"); });
    file->setObjectName("fileMenu");
    named(
        this,
        file->addAction(QString(), this,
                        [this] {
                            if (!maybeSave()) return;
                            const QString path = QFileDialog::getOpenFileName(
                                this, tr("Open a Scene or a Mesh"), QString(),
                                tr("TriGrasp scenes (*.trigrasp.json);;Meshes (%1);;All files (*)")
                                    .arg(meshPatterns()));
                            if (!path.isEmpty()) openScene(path);
                        }),
        [] { return tr("&Open\u2026"); })
        ->setShortcut(QKeySequence::Open);
    QMenu* examples = named(this, file->addMenu(QString()), [] { return tr("E&xamples"); });
    for (const QString& path : exampleScenes())
        examples->addAction(QFileInfo(path).fileName().section('.', 0, 0), this, [this, path] {
            if (maybeSave()) openScene(path);
        });
    if (examples->isEmpty())
        named(this, examples->addAction(QString()), [] {
            return tr("No example scenes found");
        })->setEnabled(false);
    QMenu* recent = named(this, file->addMenu(QString()), [] { return tr("Open &Recent"); });
    connect(recent, &QMenu::aboutToShow, this, [this, recent] { files_->recent()->fill(recent); });
    connect(files_->recent(), &RecentFiles::openRequested, this, [this](const QString& path) {
        if (maybeSave()) openScene(path);
    });
    file->addSeparator();
    named(this, file->addAction(QString(), this, &MainWindow::save), [] {
        return tr("&Save");
    })->setShortcut(QKeySequence::Save);
    named(this, file->addAction(QString(), this, &MainWindow::saveAs),
          [] { return tr("Save &As\u2026"); })
        ->setShortcuts(
            standardOr(QKeySequence::SaveAs, QKeySequence(Qt::CTRL | Qt::SHIFT | Qt::Key_S)));
    buildExportMenu();
    file->addMenu(findChild<QMenu*>("exportMenu"));
    file->addSeparator();
    named(this, file->addAction(QString(), this, &QWidget::close), [] {
        return tr("&Quit");
    })->setShortcut(QKeySequence::Quit);
}

void MainWindow::buildExportMenu() {
    auto* menu = named(this, new QMenu(this), [] { return tr("&Export"); });
    menu->setObjectName("exportMenu");
    QAction* forces =
        named(this,
              menu->addAction(QString(), this,
                              [this] {
                                  exportText(tr("Export Forces"), tr("CSV files (*.csv)"),
                                             widgets::forcesCsv(document_->solution()).toUtf8());
                              }),
              [] { return tr("&Forces as CSV\u2026"); });
    forces->setObjectName("exportForces");
    // Without a solution there are no forces: the rows were all zeros.
    connect(menu, &QMenu::aboutToShow, forces,
            [this, forces] { forces->setEnabled(document_->hasSolution()); });
    named(this,
          menu->addAction(QString(), this,
                          [this] {
                              exportText(tr("Export History"), tr("CSV files (*.csv)"),
                                         history_->toCsv().toUtf8());
                          }),
          [] { return tr("&History as CSV\u2026"); });
    named(this,
          menu->addAction(QString(), this,
                          [this] {
                              const QString path = QFileDialog::getSaveFileName(
                                  this, tr("Export Plots"), "plots.png", tr("PNG images (*.png)"));
                              QString error;
                              if (!path.isEmpty() && !plots_->exportPng(path, &error))
                                  QMessageBox::warning(this, tr("Export"), error);
                          }),
          [] { return tr("&Plots as PNG\u2026"); });
    named(this, menu->addAction(QString(), this, &MainWindow::exportReport),
          [] { return tr("&Report\u2026"); });
}

void MainWindow::exportText(const QString& title, const QString& filter, const QByteArray& bytes) {
    const QString path = QFileDialog::getSaveFileName(this, title, QString(), filter);
    QString error;
    if (!path.isEmpty() && !widgets::writeTextFile(path, bytes, &error))
        QMessageBox::warning(this, title, error);
}

void MainWindow::exportReport() {
    const QString path =
        QFileDialog::getSaveFileName(this, tr("Export Report"), "report.json", tr("JSON (*.json)"));
    if (path.isEmpty()) return;
    const QString image =
        QFileInfo(path).absoluteDir().filePath(QFileInfo(path).completeBaseName() + ".png");
    QString error;
    widgets::writeImageFile(viewport_->grabFramebuffer(), image, &error);
    QJsonObject report{
        {"format", "trigrasp.report/1"},
        {"screenshot", QFileInfo(image).fileName()},
        {"scene", QJsonDocument::fromJson(
                      QByteArray::fromStdString(scene::serializeScene(files_->sceneFor(path))))
                      .object()},
        // null without a solution, and why (zeros read as a solution with k = 0)
        {"solution", document_->hasSolution()
                         ? QJsonValue(widgets::solutionToJson(document_->solution()))
                         : QJsonValue()}};
    if (!document_->hasSolution()) report.insert("no_solution", document_->graspError());
    if (document_->hand()) report.insert("hand", widgets::handToJson(*document_->hand()));
    if (error.isEmpty()) widgets::writeTextFile(path, QJsonDocument(report).toJson(), &error);
    if (!error.isEmpty()) QMessageBox::warning(this, tr("Export Report"), error);
}

bool MainWindow::save() {
    // A bundled example is saved under a new name: Ctrl+S overwrote it, and
    // the next class found a changed example.
    if (files_->currentPath().isEmpty() || !FileController::isScenePath(files_->currentPath()) ||
        isExampleScene(files_->currentPath()))
        return saveAs();
    QString error;
    if (files_->save(files_->currentPath(), &error)) {
        autosave_->discard();  // the saved file holds the work now
        return true;
    }
    QMessageBox::warning(this, tr("Cannot save"), error);
    return false;
}

bool MainWindow::saveAs() {
    const QString current = files_->currentPath();
    const QString suggested =
        isExampleScene(current)
            ? QDir(QStandardPaths::writableLocation(QStandardPaths::DocumentsLocation))
                  .filePath(QFileInfo(current).fileName())
            : current;
    QString path = QFileDialog::getSaveFileName(this, tr("Save Scene"), suggested,
                                                tr("TriGrasp scenes (*.trigrasp.json)"));
    if (path.isEmpty()) return false;
    if (!path.endsWith(".trigrasp.json")) path += ".trigrasp.json";
    QString error;
    if (files_->save(path, &error)) {
        autosave_->discard();
        return true;
    }
    QMessageBox::warning(this, tr("Cannot save"), error);
    return false;
}

bool MainWindow::maybeSave() {
    if (!files_->isModified()) return true;
    const auto answer = QMessageBox::warning(
        this, tr("Unsaved changes"), tr("The grasp has unsaved changes. Save them?"),
        QMessageBox::Save | QMessageBox::Discard | QMessageBox::Cancel);
    if (answer == QMessageBox::Save) return save();
    return answer == QMessageBox::Discard;
}

QString MainWindow::aboutText() {
    return tr("<h3>TriGrasp %1</h3>"
              "<p>Fingertip forces of three-fingered robot grasps: the grasp matrix and its "
              "internal "
              "forces, the manipulation force, the object's displacement, and the smallest squeeze "
              "that "
              "keeps every fingertip force inside its friction cone.</p>"
              "<p>Method: Y. C. Park and G. P. Starr, \u201c"
              "Efficient fingertip force computation for object "
              "manipulation using dexterous robot hand\u201d, <i>Computers &amp; Electrical "
              "Engineering</i> "
              "16(1), 23\u2013"
              "34, 1990.</p>"
              "<p>Built with Qt %2, Eigen, NLopt, assimp and Bullet.</p>")
        .arg(QStringLiteral(TRIGRASP_VERSION), QString::fromLatin1(qVersion()));
}

void MainWindow::showAbout() { QMessageBox::about(this, tr("About TriGrasp"), aboutText()); }

void MainWindow::offerRecovery() {
    if (!autosave_->hasRecovery()) return;
    const QString from = autosave_->recoveredFrom();
    const auto answer = QMessageBox::question(
        this, tr("Recover unsaved work"),
        tr("TriGrasp did not exit cleanly. Recover the unsaved work%1?")
            .arg(from.isEmpty() ? QString() : tr(" on %1").arg(QFileInfo(from).fileName())));
    QString error;
    if (answer == QMessageBox::Yes && !autosave_->recover(&error))
        QMessageBox::warning(this, tr("Recovery failed"), error);
    if (answer != QMessageBox::Yes) autosave_->discard();
}

}  // namespace trigrasp::app
