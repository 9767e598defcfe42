// The main window: the viewport in the middle, the panels in docks, menus,
// tool bars and the status bar. It wires parts together and delegates the
// work: EditController (undo), FileController (files), Autosave, panels.
#pragma once

#include <QMainWindow>
#include <memory>
#include <optional>
#include <vector>

#include "WidgetLooks.h"
#include "viewport/ViewState.h"

class QUndoStack;

class QLabel;

namespace trigrasp::widgets {
class ClassroomPanel;
class ComparisonsView;
class HandPanel;
class GraspDocument;
class MatricesView;
class ParametersPanel;
class PlotsPanel;
class QualityPanel;
class ResultsPanel;
class JointsPanel;
class SolutionHistory;
class Viewport;
class ViewportBinding;
}  // namespace trigrasp::widgets

namespace trigrasp::app {

class Autosave;
class HandLink;
class QualityTools;
class EditController;
class FileController;

class MainWindow : public QMainWindow {
    Q_OBJECT
public:
    /// RECOVERYFOLDER: where autosave writes (empty: the user's default).
    explicit MainWindow(widgets::GraspDocument* document, QWidget* parent = nullptr,
                        const QString& recoveryFolder = QString());
    ~MainWindow() override;

    /// False on the offscreen and minimal platforms: they cannot show the
    /// window's QOpenGLWidget (Qt crashed on its first paint there).
    static bool platformCanShowWindow();

    widgets::Viewport* viewport() const { return viewport_; }
    widgets::GraspDocument* document() const { return document_; }
    bool openScene(
        const QString& path);  ///< scene or mesh; a message box on failure, the warnings after
    /// After PATH was opened: the unit guessed for a bare mesh in the status
    /// bar, and the loader's warnings there and in a window that does not wait.
    /// A file named on the command line that could not be opened: the
    /// window opens without it and says why (the status bar and a warning
    /// that does not wait).
    void showOpenFailure(const QString& path, const QString& error);
    void showOpenNotes(const QString& path, const QString& unitGuess, const QStringList& warnings);

    /// Offers the autosaved work of a crashed session, if there is any.
    void offerRecovery();
    /// Help > About: version, what it computes, the paper, the libraries.
    static QString aboutText();
    void showAbout();

    QUndoStack* undoStack() const { return stack_; }
    EditController* edits() const { return edits_; }
    FileController* files() const { return files_; }
    Autosave* autosave() const { return autosave_; }
    widgets::ParametersPanel* parameters() const { return parameters_; }
    widgets::ResultsPanel* results() const { return results_; }
    widgets::JointsPanel* joints() const { return joints_; }
    widgets::MatricesView* matrices() const { return matrices_; }
    widgets::PlotsPanel* plots() const { return plots_; }
    widgets::ClassroomPanel* classroom() const { return classroom_; }
    widgets::ComparisonsView* comparisons() const { return comparisons_; }
    widgets::SolutionHistory* history() const { return history_; }
    widgets::HandPanel* handPanel() const { return hand_; }
    widgets::QualityPanel* quality() const { return quality_; }
    QDockWidget* qualityDock() const { return qualityDock_; }
    QualityTools* qualityTools() const { return qualityTools_; }
    /// The Hand dock in front (trigrasp --connect).
    void showHandDock();
    void setClassroomMode(bool on);

protected:
    void closeEvent(QCloseEvent* e) override;
    void showEvent(QShowEvent* e) override;
    void dragEnterEvent(QDragEnterEvent* e) override;
    void dropEvent(QDropEvent* e) override;

private:
    /// The view shows O's cones, forces, basis and screw axis; the other options stay.
    void showHighlight(const widgets::ViewOptions& o);
    QLabel* statusSolution_ = nullptr;  ///< the solution line of the status bar
    QLabel* statusHand_ = nullptr;      ///< a lost or held hand link, whatever tab is in front
    void buildHandLink();
    void buildDocks();
    void buildMenus();
    void buildFileMenu();
    void buildExportMenu();
    void connectDocument();
    void connectViewport();
    void refreshPanels();
    /// The document's scene and computed mass properties in the parameters panel.
    void showParameters();
    void refreshTitle();
    void showSolutionInStatus();
    bool maybeSave();
    bool saveAs();
    bool save();
    void exportText(const QString& title, const QString& filter, const QByteArray& bytes);
    void exportReport();
    void restoreSettings();
    void saveSettings();
    void setProjectorMode(bool on);
    void applyDefaultLayout();
    void showPlotsOnceThereIsADrag();
    void restoreProjectorDocks();

    widgets::GraspDocument* document_;
    widgets::Viewport* viewport_;
    QUndoStack* stack_;
    EditController* edits_;
    FileController* files_;
    Autosave* autosave_;
    widgets::SolutionHistory* history_;
    widgets::ParametersPanel* parameters_ = nullptr;
    widgets::ResultsPanel* results_ = nullptr;
    widgets::JointsPanel* joints_ = nullptr;
    widgets::MatricesView* matrices_ = nullptr;
    widgets::PlotsPanel* plots_ = nullptr;
    QDockWidget* paramsDock_ = nullptr;
    QDockWidget* resultsDock_ = nullptr;
    QDockWidget* plotsDock_ = nullptr;
    QDockWidget* matricesDock_ = nullptr;
    QDockWidget* handDock_ = nullptr;
    QDockWidget* jointsDock_ = nullptr;
    widgets::QualityPanel* quality_ = nullptr;
    QDockWidget* qualityDock_ = nullptr;
    QualityTools* qualityTools_ = nullptr;
    std::vector<QDockWidget*> hiddenForProjector_;  ///< the docks projector mode put aside
    QByteArray layoutBeforeProjector_;              ///< saveState() when projector mode began
    WidgetLooks looksBeforeProjector_;              ///< every widget's font and header sizes then
    bool layoutRestored_ = false;  ///< a saved layout was restored, or the default one is applied
    bool classroomMode_ = false;
    /// The view options before the classroom's first highlight, until it is left.
    std::optional<widgets::ViewOptions> optionsBeforeHighlight_;
    widgets::ClassroomPanel* classroom_ = nullptr;
    widgets::HandPanel* hand_ = nullptr;
    HandLink* handLink_ = nullptr;
    widgets::ComparisonsView* comparisons_ = nullptr;
    QDockWidget* classroomDock_ = nullptr;
    widgets::ViewportBinding* binding_ = nullptr;
};

}  // namespace trigrasp::app
