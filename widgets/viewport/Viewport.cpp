#include "viewport/Viewport.h"

#include <QKeyEvent>
#include <QMouseEvent>
#include <QOpenGLContext>
#include <QOpenGLExtraFunctions>
#include <QOpenGLFramebufferObject>
#include <QWheelEvent>
#include <QtMath>
#include <cmath>

#include "viewport/OffscreenView.h"

namespace trigrasp::widgets {

Viewport::Viewport(QWidget* parent) : QOpenGLWidget(parent) {
    setFocusPolicy(Qt::StrongFocus);
    setMinimumSize(320, 240);
    // The widget's own framebuffer is single-sampled; still frames are
    // multisampled in msaa_ and resolved into it.
    QSurfaceFormat f = format();
    f.setSamples(0);
    setFormat(f);
    stillTimer_.setSingleShot(true);
    stillTimer_.setInterval(250);
    connect(&stillTimer_, &QTimer::timeout, this, &Viewport::endInteraction);
}

void Viewport::beginInteraction(bool untilRelease) {
    interacting_ = true;
    if (untilRelease)
        stillTimer_.stop();
    else if (dragButton_ == Qt::NoButton)
        stillTimer_.start();
}

void Viewport::endInteraction() {
    stillTimer_.stop();
    if (!interacting_) return;
    interacting_ = false;
    update();  // the frame at rest, anti-aliased
}

Viewport::~Viewport() {
    makeCurrent();
    releaseGL();
    doneCurrent();
    // QOpenGLWidget's destructor destroys the context, whose aboutToBeDestroyed
    // would call releaseGL on a Viewport that is no longer one (Qt asserts it).
    if (context())
        disconnect(context(), &QOpenGLContext::aboutToBeDestroyed, this, &Viewport::releaseGL);
}

void Viewport::setViewState(const ViewState* state) {
    if (state_ == state) return;
    state_ = state;
    update();
}

void Viewport::stateChanged() { update(); }

void Viewport::setMode(Mode mode) {
    if (mode_ == mode) return;
    mode_ = mode;
    emit modeChanged(mode);
    update();
}

void Viewport::frameAll() {
    if (!state_) return;
    camera_.frame(state_->objectCentre, state_->objectRadius * 1.3f);
    update();
}

void Viewport::showSceneView(const scene::CameraDesc& saved) {
    if (!state_) return;
    camera_.show(saved, state_->objectCentre, state_->objectRadius * 1.3f);  // framed as frameAll
    update();
}

void Viewport::setStandardView(Camera::View view) {
    camera_.setStandardView(view);
    update();
}

void Viewport::initializeGL() {
    connect(context(), &QOpenGLContext::aboutToBeDestroyed, this, &Viewport::releaseGL,
            Qt::UniqueConnection);
    if (!renderer_.initialize(&glError_)) emit glInitFailed(glError_);
    // Read once: the paint path looks at two integers, not the environment.
    const bool software = isSoftwareRenderer(currentRendererName());
    stillSamples_ = antialiasingSamples();
    dragSamples_ = dragSamples(software);
}

void Viewport::releaseGL() {
    makeCurrent();
    renderer_.release();
    msaa_.reset();
    doneCurrent();
}

void Viewport::resizeGL(int w, int h) { emit resized(QSize(w, h)); }

void Viewport::paintGL() {
    if (!renderer_.isInitialized() || !state_) return;
    const qreal dpr = devicePixelRatioF();
    const QSize px(int(width() * dpr), int(height() * dpr));
    const int samples = interacting_ ? dragSamples_ : stillSamples_;
    // While the user drags: the decimated copy of a large mesh; at rest the full one.
    const Renderer::Detail detail = interacting_ ? Renderer::Detail::Drag : Renderer::Detail::Full;
    if (samples > 0 && (!msaa_ || msaa_->size() != px || msaa_->format().samples() != samples)) {
        QOpenGLFramebufferObjectFormat format;
        format.setAttachment(QOpenGLFramebufferObject::Depth);
        format.setSamples(samples);
        msaa_ = std::make_unique<QOpenGLFramebufferObject>(px, format);
    }
    if (samples == 0 || !msaa_->isValid()) {
        renderer_.render(*state_, camera_, px.width(), px.height(), detail);
        lastFrameSamples_ = 0;
        return;
    }
    msaa_->bind();
    renderer_.render(*state_, camera_, px.width(), px.height(), detail);
    QOpenGLExtraFunctions* gl = context()->extraFunctions();
    gl->glBindFramebuffer(GL_READ_FRAMEBUFFER, msaa_->handle());
    gl->glBindFramebuffer(GL_DRAW_FRAMEBUFFER, defaultFramebufferObject());
    gl->glBlitFramebuffer(0, 0, px.width(), px.height(), 0, 0, px.width(), px.height(),
                          GL_COLOR_BUFFER_BIT, GL_NEAREST);
    gl->glBindFramebuffer(GL_FRAMEBUFFER, defaultFramebufferObject());
    lastFrameSamples_ = samples;
}

void Viewport::rayThrough(const QPointF& pixel, QVector3D& origin, QVector3D& direction) const {
    const QMatrix4x4 inv =
        (camera_.projection(float(width()) / float(std::max(height(), 1))) * camera_.view())
            .inverted();
    const float x = float(2.0 * pixel.x() / width() - 1.0);
    const float y = float(1.0 - 2.0 * pixel.y() / height());
    const QVector3D nearP = inv.map(QVector3D(x, y, -1.0f));
    const QVector3D farP = inv.map(QVector3D(x, y, 1.0f));
    origin = nearP;
    direction = (farP - nearP).normalized();
}

int Viewport::fingerNear(const QPointF& pixel) const {
    if (!state_) return -1;
    const QMatrix4x4 vp =
        camera_.projection(float(width()) / float(std::max(height(), 1))) * camera_.view();
    for (int i = 0; i < 3; ++i) {
        const auto& f = state_->fingers[i];
        if (!f.placed) continue;
        const QVector3D ndc = vp.map(f.tip);
        const QPointF px((ndc.x() + 1) * 0.5 * width(), (1 - ndc.y()) * 0.5 * height());
        if (QLineF(px, pixel).length() < 10.0) return i;
    }
    return -1;
}

QVector3D Viewport::trackballPoint(const QPointF& p) const {
    const float r = 0.45f * float(std::min(width(), height()));
    const float x = float(p.x() - width() / 2.0) / r, y = float(height() / 2.0 - p.y()) / r;
    const float d2 = x * x + y * y;
    const float z = d2 < 0.5f ? std::sqrt(1 - d2) : 0.5f / std::sqrt(d2);
    // Camera-space point to world: right, up, toward the eye.
    return x * camera_.right().normalized() + y * camera_.up().normalized() - z * camera_.forward();
}

void Viewport::mousePressEvent(QMouseEvent* e) {
    beginInteraction(true);
    lastPos_ = e->position();
    dragButton_ = e->button();
    draggedFinger_ = -1;
    objectDrag_ = false;
    if (e->button() != Qt::LeftButton) return;
    const bool alt = e->modifiers() & Qt::AltModifier;
    if (mode_ == Mode::PlaceContacts || alt) {
        draggedFinger_ = fingerNear(lastPos_);
        if (draggedFinger_ < 0) {
            QVector3D o, d;
            rayThrough(lastPos_, o, d);
            emit surfaceClicked(o, d);
        }
        return;
    }
    objectDrag_ = mode_ == Mode::MoveObject || mode_ == Mode::RotateObject ||
                  mode_ == Mode::MoveHand ||
                  (e->modifiers() & (Qt::ControlModifier | Qt::ShiftModifier));
}

void Viewport::mouseMoveEvent(QMouseEvent* e) {
    const QPointF pos = e->position();
    const QPointF d = pos - lastPos_;
    if (dragButton_ == Qt::LeftButton && draggedFinger_ >= 0) {
        QVector3D o, dir;
        rayThrough(pos, o, dir);
        emit contactDragged(draggedFinger_, o, dir);
    } else if (dragButton_ == Qt::LeftButton && objectDrag_) {
        const bool rotate = mode_ == Mode::RotateObject || (e->modifiers() & Qt::ShiftModifier);
        if (rotate) {
            const QVector3D a = trackballPoint(lastPos_), b = trackballPoint(pos);
            const QVector3D axis = QVector3D::crossProduct(a, b);
            const float angle = std::atan2(axis.length(), QVector3D::dotProduct(a, b));
            if (axis.length() > 0 && mode_ == Mode::MoveHand)
                emit handRotated(axis.normalized(), angle);
            else if (axis.length() > 0)
                emit objectRotated(axis.normalized(), angle);
        } else {
            const float worldPerPixel = 2.0f * camera_.distance *
                                        std::tan(qDegreesToRadians(camera_.fovYDeg) / 2) /
                                        std::max(height(), 1);
            const QVector3D delta = (float(d.x()) * camera_.right().normalized() -
                                     float(d.y()) * camera_.up().normalized()) *
                                    worldPerPixel;
            if (mode_ == Mode::MoveHand)
                emit handTranslated(delta);
            else
                emit objectTranslated(delta);
        }
    } else if (dragButton_ == Qt::LeftButton) {
        camera_.orbit(-float(d.x()) * 0.4f, float(d.y()) * 0.4f);
        update();
    } else if (dragButton_ == Qt::RightButton || dragButton_ == Qt::MiddleButton) {
        camera_.pan(float(d.x()), float(d.y()), height());
        update();
    }
    lastPos_ = pos;
}

void Viewport::mouseReleaseEvent(QMouseEvent*) {
    if (objectDrag_ || draggedFinger_ >= 0) emit dragFinished();
    dragButton_ = Qt::NoButton;
    draggedFinger_ = -1;
    objectDrag_ = false;
    endInteraction();
}

void Viewport::wheelEvent(QWheelEvent* e) {
    beginInteraction(false);
    camera_.zoom(float(e->angleDelta().y()) / 120.0f);
    update();
}

void Viewport::keyPressEvent(QKeyEvent* e) {
    const float step = state_ ? state_->objectRadius * 0.02f : 0.002f;
    const bool fine = e->modifiers() & Qt::ShiftModifier;
    const float s = fine ? step * 0.1f : step;
    if (e->key() == Qt::Key_Left || e->key() == Qt::Key_Right || e->key() == Qt::Key_Up ||
        e->key() == Qt::Key_Down || e->key() == Qt::Key_PageUp || e->key() == Qt::Key_PageDown)
        beginInteraction(false);  // held arrow keys repeat: a drag by keyboard
    switch (e->key()) {
        case Qt::Key_F:
            frameAll();
            return;
        case Qt::Key_1:
            setStandardView(Camera::View::Front);
            return;
        case Qt::Key_3:
            setStandardView(Camera::View::Right);
            return;
        case Qt::Key_7:
            setStandardView(Camera::View::Top);
            return;
        case Qt::Key_0:
            setStandardView(Camera::View::Iso);
            return;
        case Qt::Key_Left:
            emit objectTranslated(-s * camera_.right().normalized());
            emit dragFinished();
            return;
        case Qt::Key_Right:
            emit objectTranslated(s * camera_.right().normalized());
            emit dragFinished();
            return;
        case Qt::Key_Up:
            emit objectTranslated(s * camera_.up().normalized());
            emit dragFinished();
            return;
        case Qt::Key_Down:
            emit objectTranslated(-s * camera_.up().normalized());
            emit dragFinished();
            return;
        case Qt::Key_PageUp:
            emit objectRotated(camera_.forward(), fine ? 0.1f * 0.0175f : 0.0175f);
            emit dragFinished();
            return;
        case Qt::Key_PageDown:
            emit objectRotated(camera_.forward(), fine ? -0.1f * 0.0175f : -0.0175f);
            emit dragFinished();
            return;
        default:
            QOpenGLWidget::keyPressEvent(e);
    }
}

}  // namespace trigrasp::widgets
