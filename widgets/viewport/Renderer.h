// OpenGL 3.3 core renderer of a ViewState, independent of any widget: the
// viewport widget and the offscreen screenshot path both call it inside a
// current context. GL objects live from initialize() to release().
#pragma once

#include <QOpenGLBuffer>
#include <QOpenGLFunctions_3_3_Core>
#include <QOpenGLShaderProgram>
#include <QOpenGLTexture>
#include <QOpenGLVertexArrayObject>
#include <array>
#include <memory>

#include "viewport/Camera.h"
#include "viewport/MeshClusters.h"
#include "viewport/ViewState.h"

namespace trigrasp::widgets {

class Renderer : protected QOpenGLFunctions_3_3_Core {
public:
    Renderer() = default;
    ~Renderer();
    Renderer(const Renderer&) = delete;
    Renderer& operator=(const Renderer&) = delete;

    /// Needs a current 3.3 core context; returns false with a reason when the
    /// context cannot run the shaders.
    bool initialize(QString* error = nullptr);
    void release();
    bool isInitialized() const { return initialized_; }

    /// Full: the mesh as loaded. Drag: while the user drags, a decimated
    /// copy of a mesh with more than kDragTriangles (scene/Decimate.h).
    enum class Detail { Full, Drag };
    static constexpr std::size_t kDragTriangles = 20000;
    /// Draws one frame into the currently bound framebuffer.
    void render(const ViewState& state, const Camera& camera, int widthPx, int heightPx,
                Detail detail = Detail::Full);
    /// Triangles of the object a frame of DETAIL draws (after the last render).
    std::size_t meshTriangles(Detail detail) const;

private:
    struct Shape {
        QOpenGLVertexArrayObject vao;
        QOpenGLBuffer vbo{QOpenGLBuffer::VertexBuffer};
        QOpenGLBuffer ibo{QOpenGLBuffer::IndexBuffer};
        int indexCount = 0;
    };
    enum ShapeId {
        Sphere,
        Cylinder,
        Cone,
        Box,
        Disc,
        SmallSphere,
        ArrowShaft,
        ArrowHead,
        ShapeCount
    };

    void setPositionNormalLayout();  ///< for the bound VAO and VBO
    void uploadShape(Shape& shape, const std::vector<float>& v, const std::vector<unsigned>& i);
    /// The object's triangles on the GPU, with their culling clusters.
    struct Surface3d {
        Shape shape;
        std::vector<MeshCluster> clusters;
        std::size_t triangles = 0;  ///< 0: none uploaded
    };
    void uploadMesh(const scene::MeshPtr& mesh, double creaseDeg);
    void uploadSurface(Surface3d& out, const scene::MeshPtr& mesh, double creaseDeg);
    void drawMesh(const ViewState& s, const QVector3D& eyeWorld, Detail detail);
    void buildGrid();
    /// Lit: two-sided shading (open or translucent shapes); LitClosed: an
    /// opaque closed shape, back faces culled; Flat: one colour, no lighting.
    enum class Surface { Lit, LitClosed, Flat };
    void use(QOpenGLShaderProgram* program);
    void setBlending(bool on);
    void setLit(const QMatrix4x4& model, const QVector4D& color);
    void setFlat(const QMatrix4x4& model, const QVector4D& color);
    void drawShape(ShapeId id, const QMatrix4x4& model, const QVector4D& color,
                   Surface surface = Surface::Lit);
    void drawArrow(const QVector3D& tip, const QVector3D& vec, float radius,
                   const QVector4D& color);
    void drawLines(const QVector3D* points, int count, const QVector4D& color,
                   GLenum mode = GL_LINES);
    void drawFingers(const ViewState& s);
    static bool capsulesSeeThrough(const ViewState& s);
    void drawCapsule(const FingerItem& f, float alpha);
    void drawSeeThroughCapsules(const ViewState& s);
    void drawCones(const ViewState& s);
    void drawBasis(const ViewState& s);
    // HandRenderer.cpp: the scene's hand, its joints over their limit, its fingers out of reach.
    void drawHand(const ViewState& s);
    void uploadHandMeshes(const HandView& hand);
    void drawHandMarks(const ViewState& s);
    void releaseHand();
    struct OverlayTexture {
        std::unique_ptr<QOpenGLTexture> texture;
        int version = -1;
        QSize size;
    };
    void drawOverlay(const ViewState::Overlay& o, OverlayTexture& t, bool top, int w, int h);
    void drawTexturedRect(OverlayTexture& t, const QVector4D& rectNdc);
    // RendererMarks.cpp: each finger's number at its contact, its cone's rim in its colour.
    void drawConeRims(const ViewState& s);
    void drawFingerLabels(const ViewState& s, int w, int h);

    // RendererQuality.cpp: the quality map's splats and a previewed grasp.
    void drawQualityMap(const ViewState& s, int h);
    void drawGraspPreview(const ViewState& s);
    void releaseQualityMap();
    struct MapBuffer {
        std::unique_ptr<QOpenGLShaderProgram> program;
        QOpenGLVertexArrayObject vao;
        QOpenGLBuffer vbo{QOpenGLBuffer::VertexBuffer};
        int capacityFloats = 0, count = 0, version = -1;
        const void* uploaded = nullptr;
        int uMvp = -1, uScale = -1, uRadius = -1;
        bool failed = false;  ///< the program did not build: no map, the rest draws
    } map_;

    bool initialized_ = false;
    std::unique_ptr<QOpenGLShaderProgram> program_, flatProgram_, overlayProgram_;
    QOpenGLShaderProgram* current_ = nullptr;  ///< bound program, to skip redundant binds
    bool blending_ = true;
    bool flushBeforeObject_ = false;  ///< software rasteriser: overlap the surroundings' pixels
                                      ///< with the object's front end
    int uModel_ = -1, uViewProj_ = -1, uNormal_ = -1, uColor_ = -1, uEye_ = -1;
    int uFlatMvp_ = -1, uFlatColor_ = -1;
    std::array<Shape, ShapeCount> shapes_;
    std::array<Surface3d, 2> surfaces_;  ///< full, drag-time copy
    const scene::TriangleMesh* uploadedMesh_ = nullptr;
    double uploadedCrease_ = 0.0;
    bool meshCulled_ = false;
    std::vector<GLsizei> drawCounts_;  ///< per-frame multi-draw ranges, sized at upload
    std::vector<const void*> drawOffsets_;
    Shape grid_;
    int gridVertexCount_ = 0;
    float gridSpacing_ = 0.0f;
    QOpenGLVertexArrayObject linesVao_;
    QOpenGLBuffer linesVbo_{QOpenGLBuffer::VertexBuffer};
    static constexpr int kMaxLinePoints = 64;
    QOpenGLVertexArrayObject overlayVao_;
    QOpenGLBuffer overlayVbo_{QOpenGLBuffer::VertexBuffer};
    OverlayTexture legendTexture_, bannerTexture_;
    std::array<OverlayTexture, 3> labelTextures_;
    int uOverlayRect_ = -1, uOverlayImage_ = -1;
    QMatrix4x4 viewProj_;
    float projY_ = 1.0f;  ///< the projection's y scale, for sizes in pixels
    std::vector<std::unique_ptr<Shape>> handMeshes_;  ///< HandView::meshes on the GPU
    const void* uploadedHandMeshes_ = nullptr;
};

}  // namespace trigrasp::widgets
