#include "viewport/Renderer.h"

#include <Eigen/Geometry>
#include <QtMath>
#include <cmath>

#include "scene/Decimate.h"
#include "scene/SmoothNormals.h"
#include "viewport/MeshClusters.h"
#include "viewport/OffscreenView.h"
#include "viewport/Palette.h"
#include "viewport/Primitives.h"

namespace trigrasp::widgets {
namespace {

/// Model matrix taking the unit +z axis to `dir` (unit) at `origin`, scaled.
QMatrix4x4 alongAxis(const QVector3D& origin, const QVector3D& dir, float length, float radius) {
    QVector3D z = dir.normalized();
    QVector3D helper = std::abs(z.z()) < 0.9f ? QVector3D(0, 0, 1) : QVector3D(1, 0, 0);
    QVector3D x = QVector3D::crossProduct(helper, z).normalized();
    QVector3D y = QVector3D::crossProduct(z, x);
    QMatrix4x4 m(x.x() * radius, y.x() * radius, z.x() * length, origin.x(), x.y() * radius,
                 y.y() * radius, z.y() * length, origin.y(), x.z() * radius, y.z() * radius,
                 z.z() * length, origin.z(), 0, 0, 0, 1);
    return m;
}

// Amber on the safety cone's surface, where the optimal k puts the critical
// finger by design (still inside the friction cone), green with room to
// spare, red outside the safety cone. Red at the optimum read as slipping.
QVector4D marginColor(float ratio, float alpha) {
    if (std::isnan(ratio))
        return {0.55f, 0.57f, 0.6f, alpha};  // no solution: neither room nor lack of it
    if (ratio < 0) return {0.9f, 0.15f, 0.12f, alpha};
    const float t = std::min(ratio, 1.0f);
    return {0.95f * (1 - t) + 0.15f * t, 0.62f * (1 - t) + 0.75f * t, 0.1f * (1 - t) + 0.15f * t,
            alpha};
}

const QVector4D kObjectColor(0.72f, 0.74f, 0.78f, 1.0f);
const QVector4D kCollidingColor(0.95f, 0.25f, 0.2f, 1.0f);

}  // namespace

void Renderer::uploadMesh(const scene::MeshPtr& mesh, double creaseDeg) {
    uploadedMesh_ = mesh.get();
    uploadedCrease_ = creaseDeg;
    meshCulled_ = mesh && mesh->watertight;
    if (!mesh) {
        surfaces_[0].triangles = surfaces_[1].triangles = 0;
        return;
    }
    uploadSurface(surfaces_[0], mesh, creaseDeg);
    // The drag-time copy (scene/Decimate.h), made once per mesh; a mesh no
    // larger than it is drawn in full while dragging too.
    const scene::Decimated coarse = scene::decimate(mesh, kDragTriangles);
    if (coarse.mesh != mesh)
        uploadSurface(surfaces_[1], coarse.mesh, creaseDeg);
    else
        surfaces_[1].triangles = 0;
}

void Renderer::uploadSurface(Surface3d& out, const scene::MeshPtr& mesh, double creaseDeg) {
    // Crease-aware smooth shading (scene/SmoothNormals.h), the normals the
    // picker gives. A corner whose normal equals the one already pushed for
    // its vertex shares that vertex, so the vertex shader runs about once
    // per vertex, not three times per triangle; other corners (at creases)
    // get a vertex of their own.
    constexpr unsigned kUnused = ~0u;
    const scene::SmoothNormals normals(mesh);
    std::vector<float> v;
    v.reserve(mesh->vertices.size() * 6 + mesh->triangles.size() * 3);
    std::vector<unsigned> shared(mesh->vertices.size(), kUnused);
    std::vector<unsigned> idx(mesh->triangles.size() * 3);
    const auto push = [&v](const Eigen::Vector3d& p, const Eigen::Vector3f& n) {
        v.insert(v.end(), {float(p.x()), float(p.y()), float(p.z()), n.x(), n.y(), n.z()});
        return unsigned(v.size() / 6 - 1);
    };
    const auto normalOf = [&v](unsigned i) {
        return Eigen::Vector3f(v[6 * i + 3], v[6 * i + 4], v[6 * i + 5]);
    };
    for (std::size_t t = 0; t < mesh->triangles.size(); ++t) {
        const auto& tri = mesh->triangles[t];
        for (int c = 0; c < 3; ++c) {
            const std::uint32_t vi = tri[c];
            const Eigen::Vector3f n =
                normals.corner(static_cast<std::uint32_t>(t), c, creaseDeg).cast<float>();
            if (shared[vi] == kUnused) shared[vi] = push(mesh->vertices[vi], n);
            idx[3 * t + c] = normalOf(shared[vi]) == n ? shared[vi] : push(mesh->vertices[vi], n);
        }
    }
    std::vector<Eigen::Vector3f> positions(v.size() / 6);
    for (std::size_t i = 0; i < positions.size(); ++i)
        positions[i] = {v[6 * i], v[6 * i + 1], v[6 * i + 2]};
    ClusteredMesh clustered = clusterTriangles(positions, idx);
    out.clusters = std::move(clustered.clusters);
    out.triangles = mesh->triangles.size();
    drawCounts_.resize(std::max(drawCounts_.size(), out.clusters.size()), 0);
    drawOffsets_.resize(std::max(drawOffsets_.size(), out.clusters.size()), nullptr);
    uploadShape(out.shape, v, clustered.indices);
}

std::size_t Renderer::meshTriangles(Detail detail) const {
    return detail == Detail::Drag && surfaces_[1].triangles > 0 ? surfaces_[1].triangles
                                                                : surfaces_[0].triangles;
}

void Renderer::drawMesh(const ViewState& s, const QVector3D& eyeWorld, Detail detail) {
    Surface3d& surface =
        detail == Detail::Drag && surfaces_[1].triangles > 0 ? surfaces_[1] : surfaces_[0];
    surface.shape.vao.bind();
    // A rigid pose keeps facing; a mirroring or degenerate one would not.
    const bool cull = meshCulled_ && s.worldFromObject.determinant() > 0.0;
    if (!cull) {
        glDrawElements(GL_TRIANGLES, surface.shape.indexCount, GL_UNSIGNED_INT, nullptr);
        return;
    }
    // A closed, consistently wound mesh never shows a back face. GL culling
    // drops back faces after the front end has processed them; clusters that
    // face away entirely are not submitted at all. Runs of neighbouring
    // clusters become one range of the multi-draw.
    const QVector3D e = s.worldFromObject.inverted().map(eyeWorld);
    const Eigen::Vector3f eye(e.x(), e.y(), e.z());
    GLsizei runs = 0;
    std::uint32_t runEnd = ~0u;
    for (const MeshCluster& c : surface.clusters) {
        if (clusterFacesAway(c, eye)) continue;
        if (c.firstIndex == runEnd) {
            drawCounts_[std::size_t(runs - 1)] += GLsizei(c.indexCount);
        } else {
            drawCounts_[std::size_t(runs)] = GLsizei(c.indexCount);
            drawOffsets_[std::size_t(runs)] =
                reinterpret_cast<const void*>(std::uintptr_t(c.firstIndex) * sizeof(unsigned));
            ++runs;
        }
        runEnd = c.firstIndex + c.indexCount;
    }
    glEnable(GL_CULL_FACE);
    glMultiDrawElements(GL_TRIANGLES, drawCounts_.data(), GL_UNSIGNED_INT, drawOffsets_.data(),
                        runs);
    glDisable(GL_CULL_FACE);
}

void Renderer::use(QOpenGLShaderProgram* program) {
    if (current_ == program) return;
    program->bind();
    current_ = program;
}

void Renderer::setBlending(bool on) {
    if (on == blending_) return;
    if (on)
        glEnable(GL_BLEND);
    else
        glDisable(GL_BLEND);
    blending_ = on;
}

void Renderer::setLit(const QMatrix4x4& model, const QVector4D& color) {
    use(program_.get());
    setBlending(color.w() < 1.0f);
    program_->setUniformValue(uModel_, model);
    program_->setUniformValue(uNormal_, model.normalMatrix());
    program_->setUniformValue(uColor_, color);
}

void Renderer::setFlat(const QMatrix4x4& model, const QVector4D& color) {
    use(flatProgram_.get());
    setBlending(color.w() < 1.0f);
    flatProgram_->setUniformValue(uFlatMvp_, viewProj_ * model);
    flatProgram_->setUniformValue(uFlatColor_, color);
}

void Renderer::drawShape(ShapeId id, const QMatrix4x4& model, const QVector4D& color,
                         Surface surface) {
    if (surface == Surface::Flat)
        setFlat(model, color);
    else
        setLit(model, color);
    // Opaque closed shapes hide their back faces: not rasterising them
    // halves the pixels a sphere or capsule costs.
    if (surface == Surface::LitClosed) glEnable(GL_CULL_FACE);
    Shape& s = shapes_[id];
    s.vao.bind();
    glDrawElements(GL_TRIANGLES, s.indexCount, GL_UNSIGNED_INT, nullptr);
    if (surface == Surface::LitClosed) glDisable(GL_CULL_FACE);
}

void Renderer::drawArrow(const QVector3D& tip, const QVector3D& vec, float radius,
                         const QVector4D& color) {
    const float length = vec.length();
    if (!(length > radius * 0.5f)) return;
    const QVector3D dir = vec / length;
    const float head = std::min(length * 0.35f, radius * 5.0f);
    const QVector3D tail = tip - vec;
    drawShape(ArrowShaft, alongAxis(tail, dir, length - head, radius), color, Surface::LitClosed);
    // Cone apex at the tip: the unit cone opens along +z from its apex.
    drawShape(ArrowHead, alongAxis(tip, -dir, head, radius * 2.4f), color, Surface::LitClosed);
}

void Renderer::drawLines(const QVector3D* points, int count, const QVector4D& color, GLenum mode) {
    if (count <= 0) return;
    float buffer[kMaxLinePoints * 6];
    const int n = std::min(count, kMaxLinePoints);
    for (int i = 0; i < n; ++i) {
        float* b = buffer + 6 * i;
        b[0] = points[i].x();
        b[1] = points[i].y();
        b[2] = points[i].z();
        b[3] = 0;
        b[4] = 0;
        b[5] = 1;
    }
    linesVbo_.bind();
    linesVbo_.write(0, buffer, n * 6 * static_cast<int>(sizeof(float)));
    setFlat(QMatrix4x4(), color);
    linesVao_.bind();
    glDrawArrays(mode, 0, n);
}

// The cones and the force arrows lie along the finger, where its capsule
// is: at low friction (mu0 = 0.15) the capsules hid them whole. With either
// shown the capsules are drawn see-through, after the cones.
bool Renderer::capsulesSeeThrough(const ViewState& s) {
    const ViewOptions& o = s.options;
    return o.cones || o.manipulationForces || o.internalForces || o.finalForces;
}

void Renderer::drawCapsule(const FingerItem& f, float alpha) {
    const QVector3D outward = -f.normalInward;
    QVector4D c = f.colliding ? kCollidingColor : QVector4D(0.45f, 0.5f, 0.58f, 1);
    c.setW(alpha);
    const QVector3D a = f.tip + outward * f.capsuleRadius * 1.6f;
    const float len = std::max(f.capsuleLength - f.capsuleRadius * 1.6f, 0.0f);
    drawShape(Cylinder, alongAxis(a, outward, len, f.capsuleRadius), c, Surface::LitClosed);
    QMatrix4x4 end;
    end.translate(a + outward * len);
    end.scale(f.capsuleRadius);
    drawShape(Sphere, end, c, Surface::LitClosed);
}

void Renderer::drawSeeThroughCapsules(const ViewState& s) {
    if (!s.options.fingers || s.hand.shown || !capsulesSeeThrough(s)) return;
    glDepthMask(GL_FALSE);
    for (const auto& f : s.fingers)
        if (f.placed) drawCapsule(f, 0.4f);
    glDepthMask(GL_TRUE);
}

void Renderer::drawFingers(const ViewState& s) {
    const float forceRadius = s.coneHeight * 0.045f;
    for (const auto& f : s.fingers) {
        if (!f.placed) continue;
        // The finger the failure banner names has a larger red tip, so that
        // the banner's "finger 2" can be found in the view.
        const QVector4D tipColor = f.failing    ? palette::kFailingTip.view.rgba()
                                   : f.critical ? QVector4D(1.0f, 0.85f, 0.1f, 1)
                                                : QVector4D(0.95f, 0.95f, 0.3f, 1);
        QMatrix4x4 tip;
        tip.translate(f.tip);
        tip.scale(f.capsuleRadius * (f.failing ? 1.0f : 0.6f));
        drawShape(SmallSphere, tip, tipColor, Surface::LitClosed);
        if (s.options.fingers && !s.hand.shown && !capsulesSeeThrough(s)) drawCapsule(f, 1.0f);
        if (!f.hasForces) continue;
        const float scale = s.metresPerNewton;
        if (s.options.manipulationForces)
            drawArrow(f.tip, f.manipulation * scale, forceRadius, palette::kManipulation.rgba());
        if (s.options.internalForces)
            drawArrow(f.tip, f.internal * scale, forceRadius, palette::kInternal.rgba());
        if (s.options.finalForces)
            drawArrow(f.tip, f.final * scale, forceRadius * 1.3f, palette::kFinal.rgba());
    }
}

void Renderer::drawCones(const ViewState& s) {
    if (!s.options.cones) return;
    glDepthMask(GL_FALSE);
    for (const auto& f : s.fingers) {
        if (!f.placed) continue;
        const QVector3D outward = -f.normalInward;
        // Physical cone (mu0) pale; safety cone (sf mu0) coloured by the margin.
        drawShape(Cone, alongAxis(f.tip, outward, s.coneHeight, s.coneHeight * s.mu0),
                  QVector4D(0.6f, 0.7f, 0.9f, 0.18f));
        drawShape(Cone, alongAxis(f.tip, outward, s.coneHeight, s.coneHeight * s.muSafety),
                  marginColor(f.marginRatio, 0.32f));
    }
    glDepthMask(GL_TRUE);
}

void Renderer::drawBasis(const ViewState& s) {
    const auto& f = s.fingers;
    if (!(f[0].placed && f[1].placed && f[2].placed)) return;
    if (s.options.basis) {
        // The lines N1, N2, N3 lie inside the object: drawn through it, over
        // a translucent contact plane.
        glDisable(GL_DEPTH_TEST);
        const QVector3D plane[3] = {f[0].tip, f[1].tip, f[2].tip};
        drawLines(plane, 3, QVector4D(0.1f, 0.6f, 0.55f, 0.18f), GL_TRIANGLES);
        const QVector3D lines[6] = {f[0].tip, f[1].tip, f[0].tip, f[2].tip, f[1].tip, f[2].tip};
        glLineWidth(2.5f);
        drawLines(lines, 6, palette::kBasis.view.rgba());
        glEnable(GL_DEPTH_TEST);
    }
    if (s.options.screwAxis && s.hasScrewAxis) {
        const float half = s.objectRadius * 2.5f;
        const QVector3D axis[2] = {s.screwPoint - s.screwDirection * half,
                                   s.screwPoint + s.screwDirection * half};
        glLineWidth(3.0f);
        drawLines(axis, 2, palette::kScrewAxis.view.rgba());
    }
    glLineWidth(1.0f);
}

void Renderer::drawOverlay(const ViewState::Overlay& o, OverlayTexture& t, bool top, int w, int h) {
    if (o.image.isNull()) return;
    if (t.version != o.version) {
        // The legend changes text on most drag frames: its pixels are
        // replaced in place, storage is made anew only when the size changes.
        if (!t.texture->isCreated()) t.texture->create();
        t.texture->bind();
        if (t.size != o.image.size()) {
            glTexImage2D(GL_TEXTURE_2D, 0, GL_RGBA8, o.image.width(), o.image.height(), 0, GL_RGBA,
                         GL_UNSIGNED_BYTE, o.image.constBits());
            glTexParameteri(GL_TEXTURE_2D, GL_TEXTURE_MIN_FILTER, GL_NEAREST);
            glTexParameteri(GL_TEXTURE_2D, GL_TEXTURE_MAG_FILTER, GL_NEAREST);
            t.size = o.image.size();
        } else {
            glTexSubImage2D(GL_TEXTURE_2D, 0, 0, 0, o.image.width(), o.image.height(), GL_RGBA,
                            GL_UNSIGNED_BYTE, o.image.constBits());
        }
        t.version = o.version;
    }
    // Pixel-exact placement: the image keeps its size in framebuffer pixels.
    const float x1 = -1.0f + 2.0f * float(o.image.width()) / float(w);
    const float hy = 2.0f * float(o.image.height()) / float(h);
    const QVector4D rect =
        top ? QVector4D(-1.0f, 1.0f - hy, x1, 1.0f) : QVector4D(-1.0f, -1.0f, x1, -1.0f + hy);
    drawTexturedRect(t, rect);
}

void Renderer::drawTexturedRect(OverlayTexture& t, const QVector4D& rect) {
    glDisable(GL_DEPTH_TEST);
    use(overlayProgram_.get());
    setBlending(true);
    t.texture->bind(0);
    overlayProgram_->setUniformValue(uOverlayImage_, 0);
    overlayProgram_->setUniformValue(uOverlayRect_, rect);
    overlayVao_.bind();
    glDrawArrays(GL_TRIANGLE_STRIP, 0, 4);
    glEnable(GL_DEPTH_TEST);
}

void Renderer::render(const ViewState& s, const Camera& camera, int w, int h, Detail detail) {
    glViewport(0, 0, w, h);
    glClearColor(0.93f, 0.94f, 0.96f, 1.0f);
    glClear(GL_COLOR_BUFFER_BIT | GL_DEPTH_BUFFER_BIT);
    glEnable(GL_DEPTH_TEST);
    // Colour blends by source alpha; destination alpha stays 1 so that the
    // widget's framebuffer composites as an opaque image. Opaque colours
    // draw with blending off: the same pixels (alpha 1 blends to the source)
    // without reading the framebuffer back, which a software rasteriser
    // pays for on every pixel.
    glEnable(GL_BLEND);
    blending_ = true;
    glBlendFuncSeparate(GL_SRC_ALPHA, GL_ONE_MINUS_SRC_ALPHA, GL_ONE, GL_ONE_MINUS_SRC_ALPHA);
    glDisable(GL_CULL_FACE);
    if (s.mesh.get() != uploadedMesh_ || s.creaseDeg != uploadedCrease_)
        uploadMesh(s.mesh, s.creaseDeg);
    const float spacing = std::pow(10.0f, std::floor(std::log10(std::max(s.objectRadius, 1e-4f))));
    if (spacing != gridSpacing_) {
        gridSpacing_ = spacing;
        buildGrid();
    }

    const QMatrix4x4 projection = camera.projection(float(w) / float(std::max(h, 1)));
    projY_ = projection(1, 1);
    viewProj_ = projection * camera.view();
    current_ = nullptr;
    use(program_.get());
    program_->setUniformValue(uViewProj_, viewProj_);
    program_->setUniformValue(uEye_, camera.eye());

    // The static surroundings and the fingers first, then a flush: a
    // software rasteriser fills those pixels on its worker threads while
    // this thread runs the object's triangles through the front end, which
    // is the longest part of a frame with a large mesh and runs on one core.
    for (int i = 0; i < s.boxCount; ++i) {
        QMatrix4x4 m = s.boxes[i].worldFromBox;
        m.scale(s.boxes[i].halfExtents);
        drawShape(Box, m, s.boxes[i].colliding ? kCollidingColor : QVector4D(0.6f, 0.55f, 0.5f, 1),
                  Surface::LitClosed);
    }
    if (s.hasTable) {
        QMatrix4x4 table;
        table.translate(s.tableCentre.x(), s.tableCentre.y(), s.tableZ - 1e-4f * s.objectRadius);
        table.scale(s.objectRadius * 6.0f);
        // Flat colour: the table covers most of the frame.
        drawShape(Disc, table,
                  s.tableColliding ? kCollidingColor : QVector4D(0.80f, 0.75f, 0.66f, 1),
                  Surface::Flat);
    }
    if (s.options.grid && gridVertexCount_ > 0) {
        QMatrix4x4 g;
        g.translate(0, 0, s.tableZ + 2e-3f * s.objectRadius);
        setFlat(g, QVector4D(0.45f, 0.45f, 0.5f, 0.5f));
        grid_.vao.bind();
        glDrawArrays(GL_LINES, 0, gridVertexCount_);
    }
    if (s.options.axes) {
        const float a = s.objectRadius * 0.8f;
        const QVector3D o(0, 0, s.tableZ);
        const QVector3D x[2] = {o, o + QVector3D(a, 0, 0)}, y[2] = {o, o + QVector3D(0, a, 0)},
                        z[2] = {o, o + QVector3D(0, 0, a)};
        glLineWidth(2.0f);
        drawLines(x, 2, QVector4D(0.85f, 0.1f, 0.1f, 1));
        drawLines(y, 2, QVector4D(0.1f, 0.7f, 0.1f, 1));
        drawLines(z, 2, QVector4D(0.1f, 0.2f, 0.9f, 1));
        glLineWidth(1.0f);
    }
    drawFingers(s);
    drawHand(s);
    if (flushBeforeObject_) glFlush();
    if (s.mesh && surfaces_[0].triangles > 0) {
        setLit(s.worldFromObject, s.objectColliding ? kCollidingColor : kObjectColor);
        drawMesh(s, camera.eye(), detail);
        drawQualityMap(s, h);
    }
    drawGraspPreview(s);
    drawBasis(s);
    if (s.options.gizmo) {
        glDepthMask(GL_FALSE);
        QMatrix4x4 g;
        g.translate(s.objectCentre);
        g.scale(s.objectRadius * 1.1f);
        drawShape(Sphere, g, QVector4D(0.3f, 0.5f, 0.9f, 0.08f));
        glDepthMask(GL_TRUE);
    }
    drawCones(s);
    drawConeRims(s);
    drawSeeThroughCapsules(s);
    drawHandMarks(s);
    drawFingerLabels(s, w, h);
    drawOverlay(s.legend, legendTexture_, true, w, h);
    drawOverlay(s.banner, bannerTexture_, false, w, h);
    glBindVertexArray(0);
}

}  // namespace trigrasp::widgets
