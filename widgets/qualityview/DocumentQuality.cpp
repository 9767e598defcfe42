#include "qualityview/DocumentQuality.h"

#include <QCoreApplication>
#include <algorithm>
#include <cmath>

#include "document/CoreText.h"
#include "document/GraspDocument.h"
#include "quality/HoldingMeasure.h"
#include "scene/MeshTree.h"

namespace trigrasp::widgets {

QualityReading measureSceneGrasp(const quality::SceneObject& object, int edges,
                                 quality::WrenchSpace& space) {
    QualityReading r;
    r.grasp = quality::wrenchGrasp(object, object.scene.contacts, object.scene.friction.mu0, edges);
    try {
        r.wrench = space.evaluate(r.grasp);
        r.holding = quality::sceneHolding(object, object.scene.contacts);
        r.ok = true;
    } catch (const std::exception& e) {
        r.error = errorText(e);
    }
    return r;
}

std::shared_ptr<const quality::SceneObject> DocumentQuality::object(const GraspDocument& doc,
                                                                    bool withContacts) {
    const scene::MeshPtr& mesh = doc.mesh();
    if (!mesh || (withContacts && doc.placedContacts() < 3)) return nullptr;
    auto o = std::make_shared<quality::SceneObject>();
    o->scene = doc.scene();
    o->centerOfMass = doc.centreOfMassObject();
    // The largest distance to the vertices: a pass over the mesh, made again
    // only for another mesh or centre of mass (not on every drag step).
    if (mesh != lengthMesh_ || o->centerOfMass != lengthCom_) {
        length_ = quality::characteristicLength(mesh->vertices, o->centerOfMass);
        lengthMesh_ = mesh;
        lengthCom_ = o->centerOfMass;
    }
    o->characteristicLength = length_;
    o->weightNewton = doc.massKg() * o->scene.environment.gravity.norm();
    return o;
}

std::shared_ptr<const scene::MeshTree> DocumentQuality::tree(const GraspDocument& doc) {
    if (!doc.mesh()) return nullptr;
    if (doc.mesh() != treeMesh_) {
        treeMesh_ = doc.mesh();
        // The tree refers to the mesh: it keeps it alive with it.
        const auto mesh = treeMesh_;
        tree_ = std::shared_ptr<const scene::MeshTree>(
            new scene::MeshTree(*mesh), [mesh](const scene::MeshTree* t) { delete t; });
    }
    return tree_;
}

std::shared_ptr<const std::vector<quality::SurfacePoint>> DocumentQuality::samples(
    const GraspDocument& doc, int count) {
    if (!doc.mesh()) return nullptr;
    if (doc.mesh() != samplesMesh_ || count != samplesCount_) {
        samples_ = std::make_shared<const std::vector<quality::SurfacePoint>>(
            quality::sampleSurface(doc.mesh()->vertices, doc.mesh()->triangles, count, 1));
        samplesMesh_ = doc.mesh();
        samplesCount_ = count;
        double area = 0.0;
        const auto& v = doc.mesh()->vertices;
        for (const auto& t : doc.mesh()->triangles)
            area += 0.5 * (v[t[1]] - v[t[0]]).cross(v[t[2]] - v[t[0]]).norm();
        // Splats twice as wide as a sample's share of the area (random samples
        // leave gaps between them at less), so that
        // neighbours overlap and the surface reads as coloured.
        splatRadius_ = float(2.0 * std::sqrt(area / (M_PI * std::max(count, 1))));
    }
    return samples_;
}

std::optional<QualityMapInput> DocumentQuality::mapInput(const GraspDocument& doc, int finger,
                                                         quality::Measure measure, int edges) {
    const auto o = object(doc);
    if (!o) return std::nullopt;
    QualityMapInput in;
    in.samples = samples(doc, kMapSamples);
    in.grasp = quality::wrenchGrasp(*o, o->scene.contacts, o->scene.friction.mu0, edges);
    in.finger = finger;
    in.measure = measure;
    return in;
}

}  // namespace trigrasp::widgets
