// The scene's hand in the view: each link's visual elements (boxes,
// cylinders, spheres from the renderer's unit shapes; meshes uploaded once
// per hand) at their forward-kinematics poses, a ring about each joint over
// its torque limit, and a line from a finger out of reach to its contact.
#include <QQuaternion>

#include "viewport/Palette.h"
#include "viewport/Renderer.h"

namespace trigrasp::widgets {

void Renderer::releaseHand() {
    for (auto& m : handMeshes_) {
        m->vao.destroy();
        m->vbo.destroy();
        m->ibo.destroy();
    }
    handMeshes_.clear();
    uploadedHandMeshes_ = nullptr;
}

void Renderer::uploadHandMeshes(const HandView& hand) {
    releaseHand();
    uploadedHandMeshes_ = hand.meshes.get();
    if (!hand.meshes) return;
    // Flat shading: a link mesh is small, and its edges read as edges.
    std::vector<float> v;
    std::vector<unsigned> idx;
    for (const scene::MeshPtr& mesh : *hand.meshes) {
        v.clear();
        idx.clear();
        for (const auto& tri : mesh->triangles) {
            const Eigen::Vector3d& a = mesh->vertices[tri[0]];
            const Eigen::Vector3d e =
                (mesh->vertices[tri[1]] - a).cross(mesh->vertices[tri[2]] - a);
            const Eigen::Vector3d n =
                e.norm() > 0 ? Eigen::Vector3d(e.normalized()) : Eigen::Vector3d::UnitZ();
            for (int c = 0; c < 3; ++c) {
                const Eigen::Vector3d& p = mesh->vertices[tri[c]];
                v.insert(v.end(), {float(p.x()), float(p.y()), float(p.z()), float(n.x()),
                                   float(n.y()), float(n.z())});
                idx.push_back(unsigned(idx.size()));
            }
        }
        handMeshes_.push_back(std::make_unique<Shape>());
        uploadShape(*handMeshes_.back(), v, idx);
    }
}

void Renderer::drawHand(const ViewState& s) {
    const HandView& h = s.hand;
    if (!h.shown || !s.options.hand) return;
    if (h.meshes.get() != uploadedHandMeshes_) uploadHandMeshes(h);
    for (int i = 0; i < h.partCount; ++i) {
        const HandPart& p = h.parts[std::size_t(i)];
        switch (p.shape) {
            case HandPart::Shape::Box:
                drawShape(Box, p.worldFromPart, p.color, Surface::LitClosed);
                break;
            case HandPart::Shape::Cylinder:
                drawShape(Cylinder, p.worldFromPart, p.color, Surface::LitClosed);
                break;
            case HandPart::Shape::Sphere:
                drawShape(Sphere, p.worldFromPart, p.color, Surface::LitClosed);
                break;
            case HandPart::Shape::Mesh:
                if (p.mesh < 0 || std::size_t(p.mesh) >= handMeshes_.size()) break;
                // Two-sided: a URDF mesh's winding is not known to be consistent.
                setLit(p.worldFromPart, p.color);
                handMeshes_[std::size_t(p.mesh)]->vao.bind();
                glDrawElements(GL_TRIANGLES, handMeshes_[std::size_t(p.mesh)]->indexCount,
                               GL_UNSIGNED_INT, nullptr);
                break;
        }
    }
}

void Renderer::drawHandMarks(const ViewState& s) {
    const HandView& h = s.hand;
    if (!h.shown || !s.options.hand) return;
    // Drawn over the links: a ring around the joint's axis, wider than the link.
    glDisable(GL_DEPTH_TEST);
    const float r = h.markRadius * 1.6f, width = h.markRadius * 0.5f;
    for (int i = 0; i < h.jointCount; ++i) {
        const HandJointMark& j = h.joints[std::size_t(i)];
        if (!j.overLimit) continue;
        QMatrix4x4 m;
        m.translate(j.position - j.axis * (0.5f * width));
        m.rotate(QQuaternion::rotationTo(QVector3D(0, 0, 1), j.axis));
        m.scale(r, r, width);
        drawShape(Cylinder, m, palette::kOverTorque.view.rgba(0.85f));
    }
    // A finger out of reach: a line from where its tip is to where it should be.
    glLineWidth(2.5f);
    for (const HandFingerMark& f : h.fingers) {
        if (f.reached) continue;
        const QVector3D line[2] = {f.tip, f.target};
        drawLines(line, 2, palette::kOutOfReach.view.rgba());
        QMatrix4x4 m;
        m.translate(f.target);
        m.scale(h.markRadius * 0.4f);
        drawShape(SmallSphere, m, palette::kOutOfReach.view.rgba(0.7f));
    }
    glLineWidth(1.0f);
    glEnable(GL_DEPTH_TEST);
}

}  // namespace trigrasp::widgets
