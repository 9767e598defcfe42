// The QOpenGLWidget hosting the Renderer: camera interaction, picking rays
// and object dragging. It draws whatever ViewState it is given and reports
// what the user does through signals; the document computes the grasp.
#pragma once

#include <QOpenGLWidget>
#include <QPoint>
#include <QTimer>
#include <memory>

#include "viewport/Camera.h"
#include "viewport/Renderer.h"

class QOpenGLFramebufferObject;

namespace trigrasp::widgets {

class Viewport : public QOpenGLWidget {
    Q_OBJECT
public:
    /// MoveHand: a drag moves the scene's hand by its base (Shift: turns it).
    enum class Mode { Camera, MoveObject, RotateObject, PlaceContacts, MoveHand };
    Q_ENUM(Mode)

    explicit Viewport(QWidget* parent = nullptr);
    ~Viewport() override;

    void setViewState(const ViewState* state);  ///< not owned; must outlive the widget's use
    Camera& camera() { return camera_; }
    const Camera& camera() const { return camera_; }
    Mode mode() const { return mode_; }
    QString glError() const { return glError_; }
    /// Multisample count of the last frame painted: dragSamples() while the
    /// user drags or zooms, antialiasingSamples() for a frame at rest.
    int lastFrameSamples() const { return lastFrameSamples_; }
    bool interacting() const { return interacting_; }

    /// World-space ray through a widget pixel.
    void rayThrough(const QPointF& pixel, QVector3D& origin, QVector3D& direction) const;

public slots:
    void setMode(Mode mode);
    void frameAll();
    /// The view the scene saved, or framed on the object when it has none.
    void showSceneView(const scene::CameraDesc& saved);
    void setStandardView(Camera::View view);
    void stateChanged();  ///< call after the ViewState changed

signals:
    void modeChanged(Mode mode);
    /// Left click in PlaceContacts mode (or with Alt): a world ray to pick along.
    void surfaceClicked(QVector3D origin, QVector3D direction);
    /// Dragging a placed contact in PlaceContacts mode.
    void contactDragged(int finger, QVector3D origin, QVector3D direction);
    /// Object drag: translation (world metres) and rotation (axis-angle about the object centre).
    void objectTranslated(QVector3D deltaWorld);
    void objectRotated(QVector3D axisWorld, float angleRad);
    /// Hand drag (MoveHand mode): translation, and rotation about the hand's base.
    void handTranslated(QVector3D deltaWorld);
    void handRotated(QVector3D axisWorld, float angleRad);
    void dragFinished();
    void glInitFailed(QString reason);
    void resized(QSize size);

protected:
    void initializeGL() override;
    void resizeGL(int w, int h) override;
    void paintGL() override;
    void mousePressEvent(QMouseEvent* e) override;
    void mouseMoveEvent(QMouseEvent* e) override;
    void mouseReleaseEvent(QMouseEvent* e) override;
    void wheelEvent(QWheelEvent* e) override;
    void keyPressEvent(QKeyEvent* e) override;

private:
    void releaseGL();
    /// A drag, zoom or nudge is under way: frames go at drag quality until
    /// the mouse is released or, for wheel and keys, a moment has passed.
    void beginInteraction(bool untilRelease);
    void endInteraction();
    int fingerNear(const QPointF& pixel) const;
    QVector3D trackballPoint(const QPointF& pixel) const;

    const ViewState* state_ = nullptr;
    Renderer renderer_;
    Camera camera_;
    Mode mode_ = Mode::Camera;
    QPointF lastPos_;
    Qt::MouseButton dragButton_ = Qt::NoButton;
    int draggedFinger_ = -1;
    bool objectDrag_ = false;
    QString glError_;
    bool interacting_ = false;
    int stillSamples_ = 0,
        dragSamples_ = 0;  ///< from the context and the environment, at initializeGL
    int lastFrameSamples_ = -1;
    QTimer stillTimer_;
    std::unique_ptr<QOpenGLFramebufferObject>
        msaa_;  ///< still frames, resolved into the widget's framebuffer
};

}  // namespace trigrasp::widgets
