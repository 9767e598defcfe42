// MainWindow's menus, tool bars and the file and export actions behind them.
#include "MainWindow.h"

#include "AssetsDir.h"
#include "Autosave.h"
#include "EditController.h"
#include "FileController.h"
#include "RecentFiles.h"
#include "document/GraspDocument.h"
#include "panels/ClassroomPanel.h"
#include "panels/PlotsPanel.h"
#include "panels/SolutionExport.h"
#include "panels/SolutionHistory.h"
#include "scene/SceneIO.h"
#include "viewport/Viewport.h"

#include <QActionGroup>
#include <QApplication>
#include <QDockWidget>
#include <QFileDialog>
#include <QFileInfo>
#include <QInputDialog>
#include <QJsonDocument>
#include <QJsonObject>
#include <QMenuBar>
#include <QMessageBox>
#include <QSettings>
#include <QToolBar>
#include <QUndoStack>

namespace trigrasp::app {

void MainWindow::buildMenus() {
    buildFileMenu();
    QMenu* edit = menuBar()->addMenu(tr("&Edit"));
    QAction* undo = stack_->createUndoAction(this, tr("&Undo"));
    undo->setShortcut(QKeySequence::Undo);
    QAction* redo = stack_->createRedoAction(this, tr("&Redo"));
    redo->setShortcut(QKeySequence::Redo);
    edit->addAction(undo);
    edit->addAction(redo);
    edit->addSeparator();
    edit->addAction(tr("&Clear Contacts"), edits_, &EditController::clearContacts);
    edit->addAction(tr("&Reset Object Pose"), edits_, &EditController::resetPose)->setShortcut(Qt::CTRL | Qt::Key_R);
    edit->addSeparator();
    edit->addAction(tr("&Autosave Interval\u2026"), this, [this] {
        bool ok = false;
        //: seconds between two autosaves; 0 turns autosave off
        const int s = QInputDialog::getInt(this, tr("Autosave"), tr("Seconds between autosaves (0: off):"),
                                           autosave_->intervalSeconds(), 0, 3600, 5, &ok);
        if (!ok) return;
        autosave_->setIntervalSeconds(s);
        QSettings().setValue("prefs/autosaveSeconds", s);
    });

    QMenu* view = menuBar()->addMenu(tr("&View"));
    view->addAction(tr("&Frame All"), viewport_, &widgets::Viewport::frameAll)->setShortcut(Qt::Key_F);
    QAction* full = view->addAction(tr("F&ull Screen"), this, [this](bool on) { on ? showFullScreen() : showNormal(); });
    full->setCheckable(true);
    full->setShortcut(QKeySequence::FullScreen);
    QAction* projector = view->addAction(tr("&Projector Mode"), classroom_, &widgets::ClassroomPanel::setProjectorMode);
    projector->setCheckable(true);
    connect(classroom_, &widgets::ClassroomPanel::projectorModeChanged, projector, &QAction::setChecked);
    view->addSeparator();
    for (QDockWidget* d : findChildren<QDockWidget*>()) view->addAction(d->toggleViewAction());

    QToolBar* files = addToolBar(tr("File"));
    files->setObjectName("fileToolBar");
    files->addAction(undo);
    files->addAction(redo);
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

void MainWindow::buildFileMenu() {
    QMenu* file = menuBar()->addMenu(tr("&File"));
    file->addAction(tr("&Open\u2026"), this, [this] {
        if (!maybeSave()) return;
        const QString path = QFileDialog::getOpenFileName(
            this, tr("Open a Scene or a Mesh"), QString(),
            tr("TriGrasp scenes (*.trigrasp.json);;Meshes (*.obj *.stl *.ply *.off *.glb *.gltf *.dae *.fbx);;All files (*)"));
        if (!path.isEmpty()) openScene(path);
    })->setShortcut(QKeySequence::Open);
    QMenu* examples = file->addMenu(tr("&Examples"));
    for (const QString& path : exampleScenes())
        examples->addAction(QFileInfo(path).fileName().section('.', 0, 0), this, [this, path] {
            if (maybeSave()) openScene(path);
        });
    if (examples->isEmpty()) examples->addAction(tr("No example scenes found"))->setEnabled(false);
    QMenu* recent = file->addMenu(tr("Open &Recent"));
    connect(recent, &QMenu::aboutToShow, this, [this, recent] { files_->recent()->fill(recent); });
    connect(files_->recent(), &RecentFiles::openRequested, this, [this](const QString& path) {
        if (maybeSave()) openScene(path);
    });
    file->addSeparator();
    file->addAction(tr("&Save"), this, &MainWindow::save)->setShortcut(QKeySequence::Save);
    file->addAction(tr("Save &As\u2026"), this, &MainWindow::saveAs)->setShortcut(QKeySequence::SaveAs);
    buildExportMenu();
    file->addMenu(findChild<QMenu*>("exportMenu"));
    file->addSeparator();
    file->addAction(tr("&Quit"), this, &QWidget::close)->setShortcut(QKeySequence::Quit);
}

void MainWindow::buildExportMenu() {
    auto* menu = new QMenu(tr("&Export"), this);
    menu->setObjectName("exportMenu");
    const QString csv = tr("CSV files (*.csv)");
    menu->addAction(tr("&Forces as CSV\u2026"), this, [this, csv] {
        exportText(tr("Export Forces"), csv, widgets::forcesCsv(document_->solution()).toUtf8());
    });
    menu->addAction(tr("&History as CSV\u2026"), this, [this, csv] {
        exportText(tr("Export History"), csv, history_->toCsv().toUtf8());
    });
    menu->addAction(tr("&Plots as PNG\u2026"), this, [this] {
        const QString path = QFileDialog::getSaveFileName(this, tr("Export Plots"), "plots.png", tr("PNG images (*.png)"));
        QString error;
        if (!path.isEmpty() && !plots_->exportPng(path, &error)) QMessageBox::warning(this, tr("Export"), error);
    });
    menu->addAction(tr("&Report\u2026"), this, &MainWindow::exportReport);
}

void MainWindow::exportText(const QString& title, const QString& filter, const QByteArray& bytes) {
    const QString path = QFileDialog::getSaveFileName(this, title, QString(), filter);
    QString error;
    if (!path.isEmpty() && !widgets::writeTextFile(path, bytes, &error)) QMessageBox::warning(this, title, error);
}

void MainWindow::exportReport() {
    const QString path = QFileDialog::getSaveFileName(this, tr("Export Report"), "report.json", tr("JSON (*.json)"));
    if (path.isEmpty()) return;
    const QString image = QFileInfo(path).absoluteDir().filePath(QFileInfo(path).completeBaseName() + ".png");
    QString error;
    if (!viewport_->grabFramebuffer().save(image)) error = tr("cannot write the screenshot %1").arg(image);
    const QJsonObject report{
        {"format", "trigrasp.report/1"},
        {"screenshot", QFileInfo(image).fileName()},
        {"scene", QJsonDocument::fromJson(QByteArray::fromStdString(scene::serializeScene(files_->sceneFor(path)))).object()},
        {"solution", widgets::solutionToJson(document_->solution())}};
    if (error.isEmpty()) widgets::writeTextFile(path, QJsonDocument(report).toJson(), &error);
    if (!error.isEmpty()) QMessageBox::warning(this, tr("Export Report"), error);
}

bool MainWindow::save() {
    if (files_->currentPath().isEmpty() || !FileController::isScenePath(files_->currentPath())) return saveAs();
    QString error;
    if (files_->save(files_->currentPath(), &error)) return true;
    QMessageBox::warning(this, tr("Cannot save"), error);
    return false;
}

bool MainWindow::saveAs() {
    QString path = QFileDialog::getSaveFileName(this, tr("Save Scene"), files_->currentPath(),
                                                tr("TriGrasp scenes (*.trigrasp.json)"));
    if (path.isEmpty()) return false;
    if (!path.endsWith(".trigrasp.json")) path += ".trigrasp.json";
    QString error;
    if (files_->save(path, &error)) return true;
    QMessageBox::warning(this, tr("Cannot save"), error);
    return false;
}

bool MainWindow::maybeSave() {
    if (!files_->isModified()) return true;
    const auto answer = QMessageBox::warning(this, tr("Unsaved changes"),
                                             tr("The grasp has unsaved changes. Save them?"),
                                             QMessageBox::Save | QMessageBox::Discard | QMessageBox::Cancel);
    if (answer == QMessageBox::Save) return save();
    return answer == QMessageBox::Discard;
}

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
