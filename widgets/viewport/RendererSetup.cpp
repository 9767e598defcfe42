// The renderer's GL resources: its shader programs, the shapes, line and
// overlay buffers made once per context, the grid, and their release.
#include "viewport/OffscreenView.h"
#include "viewport/Primitives.h"
#include "viewport/Renderer.h"

namespace trigrasp::widgets {
namespace {

const char* kVertexShader = R"(#version 330 core
layout(location = 0) in vec3 position;
layout(location = 1) in vec3 normal;
uniform mat4 model;
uniform mat4 viewProj;
uniform mat3 normalMatrix;
out vec3 worldPos;
out vec3 worldNormal;
void main() {
    vec4 w = model * vec4(position, 1.0);
    worldPos = w.xyz;
    worldNormal = normalMatrix * normal;
    gl_Position = viewProj * w;
})";

const char* kFragmentShader = R"(#version 330 core
in vec3 worldPos;
in vec3 worldNormal;
uniform vec4 color;
uniform vec3 eye;
out vec4 fragColor;
void main() {
    vec3 n = normalize(worldNormal);
    vec3 v = normalize(eye - worldPos);
    if (dot(n, v) < 0.0) n = -n;  // two-sided: open meshes and translucent cones
    vec3 key = normalize(v + vec3(0.3, 0.2, 0.6));
    vec3 fill = normalize(vec3(-0.5, -0.3, 0.4));
    float diffuse = 0.65 * max(dot(n, key), 0.0) + 0.25 * max(dot(n, fill), 0.0);
    // x^40 by squaring: exact like pow(), without pow's exp2/log2 per fragment.
    float h = max(dot(n, normalize(key + v)), 0.0);
    float h5 = h * h;
    h5 = h5 * h5 * h;
    h5 *= h5;
    h5 *= h5;
    float spec = h5 * h5 * 0.35;
    vec3 c = color.rgb * (0.22 + diffuse) + vec3(spec);
    fragColor = vec4(c, color.a);
})";

// Unlit geometry (table, grid, lines) has no varyings to interpolate: on a
// software rasteriser the table's many pixels cost a fraction of lit ones.
const char* kFlatVertex = R"(#version 330 core
layout(location = 0) in vec3 position;
uniform mat4 modelViewProj;
void main() { gl_Position = modelViewProj * vec4(position, 1.0); })";

const char* kFlatFragment = R"(#version 330 core
uniform vec4 color;
out vec4 fragColor;
void main() { fragColor = color; })";

const char* kOverlayVertex = R"(#version 330 core
layout(location = 0) in vec2 position;
uniform vec4 rect;  // x0 y0 x1 y1 in normalised device coordinates
out vec2 uv;
void main() {
    vec2 t = position * 0.5 + 0.5;
    uv = vec2(t.x, 1.0 - t.y);
    gl_Position = vec4(mix(rect.xy, rect.zw, t), 0.0, 1.0);
})";

const char* kOverlayFragment = R"(#version 330 core
in vec2 uv;
uniform sampler2D image;
out vec4 fragColor;
void main() { fragColor = texture(image, uv); })";

/// Compiles and links one program; null with the log in *error on failure.
std::unique_ptr<QOpenGLShaderProgram> buildProgram(const char* vertex, const char* fragment,
                                                   QString* error) {
    auto p = std::make_unique<QOpenGLShaderProgram>();
    if (p->addShaderFromSourceCode(QOpenGLShader::Vertex, vertex) &&
        p->addShaderFromSourceCode(QOpenGLShader::Fragment, fragment) && p->link())
        return p;
    if (error) *error = p->log();
    return nullptr;
}

}  // namespace

Renderer::~Renderer() { release(); }

// Interleaved vertices of six floats: position (location 0), normal (1).
void Renderer::setPositionNormalLayout() {
    glEnableVertexAttribArray(0);
    glVertexAttribPointer(0, 3, GL_FLOAT, GL_FALSE, 6 * sizeof(float), nullptr);
    glEnableVertexAttribArray(1);
    glVertexAttribPointer(1, 3, GL_FLOAT, GL_FALSE, 6 * sizeof(float),
                          reinterpret_cast<void*>(3 * sizeof(float)));
}

void Renderer::uploadShape(Shape& shape, const std::vector<float>& v,
                           const std::vector<unsigned>& i) {
    if (!shape.vao.isCreated()) shape.vao.create();
    shape.vao.bind();
    if (!shape.vbo.isCreated()) shape.vbo.create();
    shape.vbo.bind();
    shape.vbo.allocate(v.data(), static_cast<int>(v.size() * sizeof(float)));
    if (!shape.ibo.isCreated()) shape.ibo.create();
    shape.ibo.bind();
    shape.ibo.allocate(i.data(), static_cast<int>(i.size() * sizeof(unsigned)));
    setPositionNormalLayout();
    shape.vao.release();
    shape.indexCount = static_cast<int>(i.size());
}

bool Renderer::initialize(QString* error) {
    if (initialized_) return true;
    if (!initializeOpenGLFunctions()) {
        if (error) *error = QStringLiteral("OpenGL 3.3 core functions are not available");
        return false;
    }
    program_ = buildProgram(kVertexShader, kFragmentShader, error);
    if (!program_) return false;
    uModel_ = program_->uniformLocation("model");
    uViewProj_ = program_->uniformLocation("viewProj");
    uNormal_ = program_->uniformLocation("normalMatrix");
    uColor_ = program_->uniformLocation("color");
    uEye_ = program_->uniformLocation("eye");

    flatProgram_ = buildProgram(kFlatVertex, kFlatFragment, error);
    if (!flatProgram_) return false;
    uFlatMvp_ = flatProgram_->uniformLocation("modelViewProj");
    uFlatColor_ = flatProgram_->uniformLocation("color");

    overlayProgram_ = buildProgram(kOverlayVertex, kOverlayFragment, error);
    if (!overlayProgram_) return false;

    // Small things get fewer triangles: on a software rasteriser every
    // triangle costs front-end time whatever its size on screen.
    const primitives::Geometry geoms[ShapeCount] = {
        primitives::sphere(24, 16), primitives::cylinder(24), primitives::cone(48),
        primitives::box(),          primitives::disc(64),     primitives::sphere(16, 10),
        primitives::cylinder(12),   primitives::cone(16)};
    for (int s = 0; s < ShapeCount; ++s)
        uploadShape(shapes_[s], geoms[s].vertices, geoms[s].indices);

    linesVao_.create();
    linesVao_.bind();
    linesVbo_.create();
    linesVbo_.setUsagePattern(QOpenGLBuffer::DynamicDraw);
    linesVbo_.bind();
    linesVbo_.allocate(kMaxLinePoints * 6 * static_cast<int>(sizeof(float)));
    setPositionNormalLayout();
    linesVao_.release();

    overlayVao_.create();
    overlayVao_.bind();
    overlayVbo_.create();
    overlayVbo_.bind();
    const float quadCorners[] = {-1, -1, 1, -1, -1, 1, 1, 1};
    overlayVbo_.allocate(quadCorners, sizeof(quadCorners));
    glEnableVertexAttribArray(0);
    glVertexAttribPointer(0, 2, GL_FLOAT, GL_FALSE, 2 * sizeof(float), nullptr);
    overlayVao_.release();
    uOverlayRect_ = overlayProgram_->uniformLocation("rect");
    uOverlayImage_ = overlayProgram_->uniformLocation("image");
    flushBeforeObject_ = isSoftwareRenderer(currentRendererName());
    legendTexture_.texture = std::make_unique<QOpenGLTexture>(QOpenGLTexture::Target2D);
    bannerTexture_.texture = std::make_unique<QOpenGLTexture>(QOpenGLTexture::Target2D);
    for (OverlayTexture& t : labelTextures_)
        t.texture = std::make_unique<QOpenGLTexture>(QOpenGLTexture::Target2D);
    initialized_ = true;
    return true;
}

void Renderer::release() {
    if (!initialized_) return;
    for (auto& s : shapes_) {
        s.vao.destroy();
        s.vbo.destroy();
        s.ibo.destroy();
    }
    for (Surface3d& m : surfaces_) {
        m.shape.vao.destroy();
        m.shape.vbo.destroy();
        m.shape.ibo.destroy();
        m.triangles = 0;
    }
    releaseHand();
    releaseQualityMap();
    grid_.vao.destroy();
    grid_.vbo.destroy();
    linesVao_.destroy();
    linesVbo_.destroy();
    overlayVao_.destroy();
    overlayVbo_.destroy();
    legendTexture_ = {};
    bannerTexture_ = {};
    labelTextures_ = {};
    program_.reset();
    flatProgram_.reset();
    overlayProgram_.reset();
    current_ = nullptr;
    uploadedMesh_ = nullptr;
    initialized_ = false;
}

void Renderer::buildGrid() {
    // A 21 x 21 line grid whose spacing is a power of ten near the object size.
    std::vector<float> v;
    const int n = 10;
    for (int i = -n; i <= n; ++i) {
        const float a = float(i) * gridSpacing_, e = float(n) * gridSpacing_;
        v.insert(v.end(),
                 {a, -e, 0, 0, 0, 1, a, e, 0, 0, 0, 1, -e, a, 0, 0, 0, 1, e, a, 0, 0, 0, 1});
    }
    if (!grid_.vao.isCreated()) grid_.vao.create();
    grid_.vao.bind();
    if (!grid_.vbo.isCreated()) grid_.vbo.create();
    grid_.vbo.bind();
    grid_.vbo.allocate(v.data(), static_cast<int>(v.size() * sizeof(float)));
    setPositionNormalLayout();
    grid_.vao.release();
    gridVertexCount_ = static_cast<int>(v.size() / 6);
}

}  // namespace trigrasp::widgets
