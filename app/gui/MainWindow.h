// The main window: the viewport in the middle, menus, tool bar, status bar.
#pragma once

#include <QMainWindow>

namespace trigrasp::widgets {
class GraspDocument;
class Viewport;
}  // namespace trigrasp::widgets

namespace trigrasp::app {

class MainWindow : public QMainWindow {
    Q_OBJECT
public:
    explicit MainWindow(widgets::GraspDocument* document, QWidget* parent = nullptr);

    widgets::Viewport* viewport() const { return viewport_; }
    bool openScene(const QString& path);

private:
    void buildMenus();
    void connectViewport();
    void showSolutionInStatus();
    void pickContact(const QVector3D& origin, const QVector3D& direction, int finger);

    widgets::GraspDocument* document_;
    widgets::Viewport* viewport_;
    int nextContact_ = 0;
};

}  // namespace trigrasp::app
