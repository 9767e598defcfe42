// Renders a ViewState without a window: QOffscreenSurface + framebuffer
// object. Used for --screenshot, baseline tests and the frame benchmark.
#pragma once

#include "viewport/Renderer.h"

#include <QImage>
#include <QSize>
#include <memory>

class QOffscreenSurface;
class QOpenGLContext;
class QOpenGLFramebufferObject;

namespace trigrasp::widgets {

class OffscreenView {
public:
    OffscreenView();
    ~OffscreenView();

    /// Creates the context and framebuffer; false with a reason when no
    /// OpenGL 3.3 context can be made (no display, no driver).
    bool create(QSize size, QString* error);
    /// Draws one frame; returns the image only when grab is set.
    QImage render(const ViewState& state, const Camera& camera, bool grab = true);
    /// Waits for the GPU to finish the frame (for timing).
    void finish();
    QSize size() const { return size_; }

private:
    std::unique_ptr<QOffscreenSurface> surface_;
    std::unique_ptr<QOpenGLContext> context_;
    std::unique_ptr<QOpenGLFramebufferObject> msaa_, resolved_;
    Renderer renderer_;
    QSize size_;
};

/// Multisample count: 4 unless TRIGRASP_MSAA says otherwise.
int antialiasingSamples();
/// The surface format every GL path of the application uses (3.3 core, 4x MSAA).
QSurfaceFormat defaultSurfaceFormat();

}  // namespace trigrasp::widgets
