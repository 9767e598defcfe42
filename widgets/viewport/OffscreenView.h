// Renders a ViewState without a window: QOffscreenSurface + framebuffer
// object. Used for --screenshot, baseline tests and the frame benchmark.
#pragma once

#include <QImage>
#include <QSize>
#include <memory>

#include "viewport/Renderer.h"

class QOffscreenSurface;
class QOpenGLContext;
class QOpenGLFramebufferObject;

namespace trigrasp::widgets {

/// A still frame is anti-aliased with antialiasingSamples() and draws the
/// full mesh; a frame drawn while the user drags uses dragSamples(), which
/// is no multisampling on a software rasteriser (it triples the frame time
/// there) and the still count on a GPU, and the decimated copy of a large
/// mesh (Renderer::Detail::Drag), as the viewport does.
enum class FrameQuality { Still, Drag };

class OffscreenView {
public:
    OffscreenView();
    ~OffscreenView();

    /// Creates the context and framebuffer; false with a reason when no
    /// OpenGL 3.3 context can be made (no display, no driver).
    bool create(QSize size, QString* error);
    /// Draws one frame; returns the image only when grab is set.
    QImage render(const ViewState& state, const Camera& camera, bool grab = true,
                  FrameQuality quality = FrameQuality::Still);
    /// Multisample count a frame of this quality is drawn with.
    int samples(FrameQuality quality) const;
    /// Triangles of the object a frame of QUALITY draws (after a render).
    std::size_t meshTriangles(FrameQuality quality) const {
        return renderer_.meshTriangles(quality == FrameQuality::Drag ? Renderer::Detail::Drag
                                                                     : Renderer::Detail::Full);
    }
    /// GL_RENDERER of the context (after create()).
    QString rendererName() const { return rendererName_; }
    /// Waits for the GPU to finish the frame (for timing).
    void finish();
    QSize size() const { return size_; }

private:
    std::unique_ptr<QOffscreenSurface> surface_;
    std::unique_ptr<QOpenGLContext> context_;
    std::unique_ptr<QOpenGLFramebufferObject> msaa_,
        single_;  ///< still target; drag target and resolve
    Renderer renderer_;
    QSize size_;
    QString rendererName_;
    int stillSamples_ = 0, dragSamples_ = 0;
};

/// Multisample count of still frames: 4 unless TRIGRASP_MSAA says otherwise.
int antialiasingSamples();
/// True for a renderer string of a CPU rasteriser (Mesa llvmpipe, softpipe,
/// swrast; SwiftShader).
bool isSoftwareRenderer(const QString& glRenderer);
/// Multisample count of drag frames: TRIGRASP_DRAG_MSAA when set, else 0 on
/// a software rasteriser and antialiasingSamples() otherwise.
int dragSamples(bool softwareRenderer);
/// GL_RENDERER of the current context.
QString currentRendererName();
/// The surface format every GL path of the application uses: 3.3 core and
/// no multisampling of the window itself (frames are multisampled in a
/// framebuffer object of the renderer's own, so that drags can go without).
QSurfaceFormat defaultSurfaceFormat();

}  // namespace trigrasp::widgets
