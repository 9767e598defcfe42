// The window's quality tools besides the Quality panel (docs/quality.md,
// "In the window"): the quality map (View > Quality Map, its measure, its
// colour bar over the view, the dragged contact from the view) and
// Edit > Find Grasps. Their menu entries go into the window's menus.
#pragma once

#include <QObject>

class QAction;
class QActionGroup;
class QMenu;

namespace trigrasp::widgets {
class GraspDocument;
class QualityMapBar;
class QualityMapController;
class FindGraspsDialog;
class Viewport;
}  // namespace trigrasp::widgets

namespace trigrasp::app {

class MainWindow;

class QualityTools : public QObject {
    Q_OBJECT
public:
    explicit QualityTools(MainWindow* window);

    widgets::QualityMapController* map() const { return map_; }
    widgets::QualityMapBar* mapBar() const { return bar_; }
    QAction* mapAction() const { return mapAction_; }
    /// The map's measure actions, in the order of widgets::kMapMeasures.
    QMenu* mapMeasureMenu() const { return measureMenu_; }
    QAction* findGraspsAction() const { return findAction_; }
    /// Edit > Find Grasps' dialog, made the first time it is opened.
    widgets::FindGraspsDialog* findGraspsDialog();

public slots:
    void showFindGrasps();

protected:
    bool eventFilter(QObject* watched, QEvent* e) override;

private:
    void retranslate();

    MainWindow* window_;
    widgets::QualityMapController* map_;
    widgets::QualityMapBar* bar_;
    QAction* mapAction_ = nullptr;
    QMenu* measureMenu_ = nullptr;
    QAction* findAction_ = nullptr;
    widgets::FindGraspsDialog* find_ = nullptr;
};

}  // namespace trigrasp::app
