// The quality map's splats (docs/quality.md, "In the window"): one point
// per surface sample in its colour, as large on screen as its share of the
// surface, uploaded when the map changes (into storage made once per sample
// count); and a previewed grasp's contacts in the fingers' colours.
#include "viewport/FingerStyle.h"
#include "viewport/Renderer.h"

namespace trigrasp::widgets {
namespace {

const char* kMapVertex = R"(#version 330 core
layout(location = 0) in vec3 position;
layout(location = 1) in vec3 color;
uniform mat4 modelViewProj;
uniform float pixelsPerUnit;  // framebuffer pixels per metre at clip w = 1
uniform float radius;         // metres
out vec3 splatColor;
void main() {
    gl_Position = modelViewProj * vec4(position, 1.0);
    gl_PointSize = clamp(2.0 * radius * pixelsPerUnit / gl_Position.w, 2.0, 48.0);
    splatColor = color;
})";

const char* kMapFragment = R"(#version 330 core
in vec3 splatColor;
out vec4 fragColor;
void main() {
    vec2 d = gl_PointCoord - vec2(0.5);
    if (dot(d, d) > 0.25) discard;  // round splats
    fragColor = vec4(splatColor, 1.0);
})";

}  // namespace

void Renderer::releaseQualityMap() {
    map_.vao.destroy();
    map_.vbo.destroy();
    map_.program.reset();
    map_.capacityFloats = map_.count = 0;
    map_.version = -1;
    map_.uploaded = nullptr;
    map_.failed = false;
}

void Renderer::drawQualityMap(const ViewState& s, int h) {
    const QualityMapItem& m = s.qualityMap;
    if (!m.shown || !m.points || m.points->empty() || map_.failed) return;
    if (!map_.program) {
        map_.program = std::make_unique<QOpenGLShaderProgram>();
        if (!map_.program->addShaderFromSourceCode(QOpenGLShader::Vertex, kMapVertex) ||
            !map_.program->addShaderFromSourceCode(QOpenGLShader::Fragment, kMapFragment) ||
            !map_.program->link()) {
            map_.failed = true;
            return;
        }
        map_.uMvp = map_.program->uniformLocation("modelViewProj");
        map_.uScale = map_.program->uniformLocation("pixelsPerUnit");
        map_.uRadius = map_.program->uniformLocation("radius");
        map_.vao.create();
        map_.vbo.create();
        map_.vbo.setUsagePattern(QOpenGLBuffer::DynamicDraw);
    }
    map_.vao.bind();
    if (map_.version != m.version || map_.uploaded != m.points.get()) {
        const std::vector<float>& p = *m.points;
        map_.vbo.bind();
        const int floats = int(p.size());
        if (floats > map_.capacityFloats) {
            map_.vbo.allocate(p.data(), floats * int(sizeof(float)));
            map_.capacityFloats = floats;
            glEnableVertexAttribArray(0);
            glVertexAttribPointer(0, 3, GL_FLOAT, GL_FALSE, 6 * sizeof(float), nullptr);
            glEnableVertexAttribArray(1);
            glVertexAttribPointer(1, 3, GL_FLOAT, GL_FALSE, 6 * sizeof(float),
                                  reinterpret_cast<void*>(3 * sizeof(float)));
        } else {
            map_.vbo.write(0, p.data(), floats * int(sizeof(float)));
        }
        map_.count = floats / 6;
        map_.version = m.version;
        map_.uploaded = m.points.get();
    }
    use(map_.program.get());
    setBlending(false);
    // Points of a fixed size in metres: the projection's y scale times half
    // the framebuffer's height is pixels per metre at unit depth.
    const QMatrix4x4 mvp = viewProj_ * s.worldFromObject;
    map_.program->setUniformValue(map_.uMvp, mvp);
    map_.program->setUniformValue(map_.uScale, projY_ * 0.5f * float(h));
    map_.program->setUniformValue(map_.uRadius, m.splatRadius);
    glEnable(GL_PROGRAM_POINT_SIZE);
    glDrawArrays(GL_POINTS, 0, map_.count);
    glDisable(GL_PROGRAM_POINT_SIZE);
}

void Renderer::drawGraspPreview(const ViewState& s) {
    const GraspPreviewItem& p = s.preview;
    if (!p.shown) return;
    // Drawn through the object: a preview on the far side is still seen.
    glDisable(GL_DEPTH_TEST);
    const float r = s.coneHeight * 0.18f;
    for (int i = 0; i < 3; ++i) {
        const QColor c = fingerColor(i + 1);
        const QVector4D color(c.redF(), c.greenF(), c.blueF(), 1.0f);
        const QVector3D tip = s.worldFromObject.map(p.position[i]);
        const QVector3D out = -s.worldFromObject.mapVector(p.normalInward[i]).normalized();
        QMatrix4x4 m;
        m.translate(tip);
        m.scale(r);
        drawShape(SmallSphere, m, color, Surface::LitClosed);
        const QVector3D line[2] = {tip, tip + out * s.coneHeight};
        glLineWidth(3.0f);
        drawLines(line, 2, color);
    }
    glLineWidth(1.0f);
    glEnable(GL_DEPTH_TEST);
}

}  // namespace trigrasp::widgets
