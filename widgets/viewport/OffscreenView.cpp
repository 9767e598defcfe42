#include "viewport/OffscreenView.h"

#include <QOffscreenSurface>
#include <QOpenGLContext>
#include <QOpenGLFramebufferObject>
#include <QOpenGLFunctions>
#include <algorithm>

namespace trigrasp::widgets {

namespace {
int samplesFromEnvironment(const char* name, int fallback) {
    bool ok = false;
    const int n = qEnvironmentVariableIntValue(name, &ok);
    return ok ? std::clamp(n, 0, 16) : fallback;
}
}  // namespace

int antialiasingSamples() { return samplesFromEnvironment("TRIGRASP_MSAA", 4); }

bool isSoftwareRenderer(const QString& r) {
    for (const char* name : {"llvmpipe", "softpipe", "swrast", "SwiftShader"})
        if (r.contains(QLatin1String(name), Qt::CaseInsensitive)) return true;
    return false;
}

int dragSamples(bool softwareRenderer) {
    return samplesFromEnvironment("TRIGRASP_DRAG_MSAA",
                                  softwareRenderer ? 0 : antialiasingSamples());
}

QString currentRendererName() {
    QOpenGLContext* c = QOpenGLContext::currentContext();
    if (!c) return {};
    return QString::fromLatin1(
        reinterpret_cast<const char*>(c->functions()->glGetString(GL_RENDERER)));
}

QSurfaceFormat defaultSurfaceFormat() {
    QSurfaceFormat f;
    f.setVersion(3, 3);
    f.setProfile(QSurfaceFormat::CoreProfile);
    f.setDepthBufferSize(24);
    f.setSamples(0);
    return f;
}

OffscreenView::OffscreenView() = default;

OffscreenView::~OffscreenView() {
    if (context_ && surface_ && context_->makeCurrent(surface_.get())) {
        renderer_.release();
        msaa_.reset();
        single_.reset();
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
    rendererName_ = currentRendererName();
    stillSamples_ = antialiasingSamples();
    dragSamples_ = dragSamples(isSoftwareRenderer(rendererName_));
    QOpenGLFramebufferObjectFormat format;
    format.setAttachment(QOpenGLFramebufferObject::Depth);
    single_ = std::make_unique<QOpenGLFramebufferObject>(size, format);
    if (std::max(stillSamples_, dragSamples_) > 0) {
        format.setSamples(std::max(stillSamples_, dragSamples_));
        msaa_ = std::make_unique<QOpenGLFramebufferObject>(size, format);
    }
    if (!single_->isValid() || (msaa_ && !msaa_->isValid())) {
        if (error)
            *error = QStringLiteral("cannot create a %1x%2 framebuffer")
                         .arg(size.width())
                         .arg(size.height());
        return false;
    }
    return renderer_.initialize(error);
}

int OffscreenView::samples(FrameQuality quality) const {
    return quality == FrameQuality::Drag ? dragSamples_ : stillSamples_;
}

QImage OffscreenView::render(const ViewState& state, const Camera& camera, bool grab,
                             FrameQuality quality) {
    context_->makeCurrent(surface_.get());
    // The multisampled target exists for still frames; a drag frame on a
    // GPU (dragSamples() > 0) uses it too.
    QOpenGLFramebufferObject* target = samples(quality) > 0 && msaa_ ? msaa_.get() : single_.get();
    target->bind();
    renderer_.render(
        state, camera, size_.width(), size_.height(),
        quality == FrameQuality::Drag ? Renderer::Detail::Drag : Renderer::Detail::Full);
    target->release();
    if (!grab) return {};
    if (target != single_.get()) QOpenGLFramebufferObject::blitFramebuffer(single_.get(), target);
    return single_->toImage(true);
}

void OffscreenView::finish() {
    context_->makeCurrent(surface_.get());
    context_->functions()->glFinish();
}

}  // namespace trigrasp::widgets
