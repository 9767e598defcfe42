#include "MainWindow.h"

#include "document/GraspDocument.h"
#include "viewport/Viewport.h"

#include <QAction>
#include <QActionGroup>
#include <QApplication>
#include <QFileDialog>
#include <QKeySequence>
#include <QLocale>
#include <QMenuBar>
#include <QMessageBox>
#include <QStatusBar>
#include <QToolBar>
#include <Eigen/Geometry>

namespace trigrasp::app {

MainWindow::MainWindow(widgets::GraspDocument* document, QWidget* parent)
    : QMainWindow(parent), document_(document), viewport_(new widgets::Viewport(this)) {
    setWindowTitle(tr("TriGrasp"));
    setCentralWidget(viewport_);
    viewport_->setViewState(&document_->viewState());
    buildMenus();
    connectViewport();
    resize(1280, 800);
    viewport_->frameAll();
    showSolutionInStatus();
}

bool MainWindow::openScene(const QString& path) {
    QString error;
    if (!document_->loadScene(path, &error)) {
        QMessageBox::warning(this, tr("Cannot open scene"),
                             tr("The scene %1 could not be opened:\n%2").arg(path, error));
        return false;
    }
    viewport_->frameAll();
    return true;
}

void MainWindow::buildMenus() {
    QMenu* file = menuBar()->addMenu(tr("&File"));
    QAction* open = file->addAction(tr("&Open Scene..."), this, [this] {
        const QString path = QFileDialog::getOpenFileName(this, tr("Open Scene"), QString(),
                                                          tr("TriGrasp scenes (*.trigrasp.json)"));
        if (!path.isEmpty()) openScene(path);
    });
    open->setShortcut(QKeySequence::Open);
    file->addSeparator();
    QAction* quit = file->addAction(tr("&Quit"), qApp, &QApplication::closeAllWindows);
    quit->setShortcut(QKeySequence::Quit);

    QMenu* view = menuBar()->addMenu(tr("&View"));
    view->addAction(tr("&Frame All"), viewport_, &widgets::Viewport::frameAll)->setShortcut(Qt::Key_F);
    QAction* full = view->addAction(tr("F&ull Screen"), this, [this](bool on) {
        on ? showFullScreen() : showNormal();
    });
    full->setCheckable(true);
    full->setShortcut(QKeySequence::FullScreen);

    QMenu* grasp = menuBar()->addMenu(tr("&Grasp"));
    grasp->addAction(tr("&Reset Object Pose"), document_, &widgets::GraspDocument::resetPose)
        ->setShortcut(Qt::CTRL | Qt::Key_R);
    grasp->addAction(tr("&Clear Contacts"), this, [this] {
        document_->clearContacts();
        nextContact_ = 0;
    });

    QToolBar* modes = addToolBar(tr("Interaction"));
    modes->setObjectName("interactionToolBar");
    auto* group = new QActionGroup(this);
    const std::pair<QString, widgets::Viewport::Mode> entries[] = {
        {tr("Camera"), widgets::Viewport::Mode::Camera},
        {tr("Move Object"), widgets::Viewport::Mode::MoveObject},
        {tr("Rotate Object"), widgets::Viewport::Mode::RotateObject},
        {tr("Place Contacts"), widgets::Viewport::Mode::PlaceContacts}};
    for (const auto& [label, mode] : entries) {
        QAction* a = modes->addAction(label, viewport_, [this, m = mode] { viewport_->setMode(m); });
        a->setCheckable(true);
        a->setChecked(mode == viewport_->mode());
        group->addAction(a);
    }
}

void MainWindow::connectViewport() {
    using widgets::Viewport;
    connect(document_, &widgets::GraspDocument::viewChanged, viewport_, &Viewport::stateChanged);
    connect(document_, &widgets::GraspDocument::solutionChanged, this, &MainWindow::showSolutionInStatus);
    connect(viewport_, &Viewport::resized, document_, &widgets::GraspDocument::setViewSize);
    connect(viewport_, &Viewport::objectTranslated, this, [this](QVector3D d) {
        document_->translate(Eigen::Vector3d(d.x(), d.y(), d.z()));
    });
    connect(viewport_, &Viewport::objectRotated, this, [this](QVector3D axis, float angle) {
        document_->rotateAboutCentre(Eigen::Vector3d(axis.x(), axis.y(), axis.z()), angle);
    });
    connect(viewport_, &Viewport::surfaceClicked, this, [this](QVector3D o, QVector3D d) {
        pickContact(o, d, nextContact_);
    });
    connect(viewport_, &Viewport::contactDragged, this,
            [this](int finger, QVector3D o, QVector3D d) { pickContact(o, d, finger); });
    connect(viewport_, &Viewport::glInitFailed, this, [this](const QString& reason) {
        QMessageBox::critical(this, tr("OpenGL"), tr("The 3D view cannot start: %1").arg(reason));
    });
}

void MainWindow::pickContact(const QVector3D&, const QVector3D&, int) {
    statusBar()->showMessage(tr("Contact picking is not available yet"), 3000);
}

void MainWindow::showSolutionInStatus() {
    const auto& s = document_->solution();
    if (!document_->hasSolution()) {
        statusBar()->showMessage(document_->graspError());
        return;
    }
    const QLocale loc;
    statusBar()->showMessage(s.feasible ? tr("k = %1 N, feasible").arg(loc.toString(s.k, 'f', 3))
                                        : tr("k = %1 N, not feasible").arg(loc.toString(s.k, 'f', 3)));
}

}  // namespace trigrasp::app
