#include "viewport/OffscreenView.h"

#include <QOffscreenSurface>
#include <QOpenGLContext>
#include <QOpenGLFramebufferObject>
#include <QOpenGLFunctions>
#include <algorithm>

namespace trigrasp::widgets {

int antialiasingSamples() {
    // TRIGRASP_MSAA=0 turns multisampling off (slow software renderers).
    bool ok = false;
    const int n = qEnvironmentVariableIntValue("TRIGRASP_MSAA", &ok);
    return ok ? std::clamp(n, 0, 16) : 4;
}

QSurfaceFormat defaultSurfaceFormat() {
    QSurfaceFormat f;
    f.setVersion(3, 3);
    f.setProfile(QSurfaceFormat::CoreProfile);
    f.setDepthBufferSize(24);
    f.setSamples(antialiasingSamples());
    return f;
}

OffscreenView::OffscreenView() = default;

OffscreenView::~OffscreenView() {
    if (context_ && surface_ && context_->makeCurrent(surface_.get())) {
        renderer_.release();
        msaa_.reset();
        resolved_.reset();
        context_->doneCurrent();
    }
}

bool OffscreenView::create(QSize size, QString* error) {
    size_ = size;
    surface_ = std::make_unique<QOffscreenSurface>();
    surface_->setFormat(defaultSurfaceFormat());
    surface_->create();
    context_ = std::make_unique<QOpenGLContext>();
    context_->setFormat(defaultSurfaceFormat());
    if (!surface_->isValid() || !context_->create() || !context_->makeCurrent(surface_.get())) {
        if (error) *error = QStringLiteral("no OpenGL context could be created");
        return false;
    }
    const QSurfaceFormat got = context_->format();
    if (got.majorVersion() * 10 + got.minorVersion() < 33) {
        if (error)
            *error = QStringLiteral("OpenGL 3.3 is needed, the driver offers %1.%2")
                         .arg(got.majorVersion())
                         .arg(got.minorVersion());
        return false;
    }
    QOpenGLFramebufferObjectFormat msaa;
    msaa.setAttachment(QOpenGLFramebufferObject::Depth);
    msaa.setSamples(antialiasingSamples());
    msaa_ = std::make_unique<QOpenGLFramebufferObject>(size, msaa);
    resolved_ = std::make_unique<QOpenGLFramebufferObject>(size);
    if (!msaa_->isValid() || !resolved_->isValid()) {
        if (error) *error = QStringLiteral("cannot create a %1x%2 framebuffer").arg(size.width()).arg(size.height());
        return false;
    }
    return renderer_.initialize(error);
}

QImage OffscreenView::render(const ViewState& state, const Camera& camera, bool grab) {
    context_->makeCurrent(surface_.get());
    msaa_->bind();
    renderer_.render(state, camera, size_.width(), size_.height());
    msaa_->release();
    if (!grab) return {};
    QOpenGLFramebufferObject::blitFramebuffer(resolved_.get(), msaa_.get());
    return resolved_->toImage(true);
}

void OffscreenView::finish() {
    context_->makeCurrent(surface_.get());
    context_->functions()->glFinish();
}

}  // namespace trigrasp::widgets
