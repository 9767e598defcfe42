// The quality measures' view of the open grasp (docs/quality.md): the
// document's scene and object as core/scenequality takes them, the mesh's
// search tree for the robust measures and its surface samples for the
// quality map, each made again only when what it depends on changed.
#pragma once

#include <QString>
#include <cstdint>
#include <limits>
#include <memory>
#include <optional>
#include <vector>

#include "quality/SurfaceSamples.h"
#include "quality/WrenchSpace.h"
#include "qualityview/QualityMap.h"
#include "scenequality/SceneQuality.h"

namespace trigrasp::scene {
class MeshTree;
struct TriangleMesh;
}  // namespace trigrasp::scene

namespace trigrasp::widgets {

class GraspDocument;

/// Every measure of one grasp, or why there is none.
struct QualityReading {
    bool ok = false;
    QString error;  ///< translated, when not ok
    quality::WrenchGrasp grasp;
    quality::WrenchQuality wrench;
    quality::HoldingQuality holding;
};

/// Every measure of OBJECT's scene contacts with EDGES cone edges and the
/// scene's mu0, the values trigrasp-cli quality gives. SPACE: the caller's
/// evaluator (one per thread).
QualityReading measureSceneGrasp(const quality::SceneObject& object, int edges,
                                 quality::WrenchSpace& space);

class DocumentQuality {
public:
    /// The document's scene and object; null without a mesh, or without
    /// three placed contacts when WITHCONTACTS.
    std::shared_ptr<const quality::SceneObject> object(const GraspDocument& doc,
                                                       bool withContacts = true);
    /// The mesh's search tree (built once per mesh); null without a mesh.
    std::shared_ptr<const scene::MeshTree> tree(const GraspDocument& doc);
    /// COUNT area-weighted samples of the mesh's surface (seed 1), made once per mesh.
    std::shared_ptr<const std::vector<quality::SurfacePoint>> samples(const GraspDocument& doc,
                                                                      int count);
    /// The quality map's input: kMapSamples samples, the scene's contacts, mu0
    /// and EDGES, contact FINGER the one that moves; none without an object.
    std::optional<QualityMapInput> mapInput(const GraspDocument& doc, int finger,
                                            quality::Measure measure, int edges);
    /// A splat's radius: about the share of the surface of one of the samples
    /// (after samples() or mapInput()).
    float splatRadius() const { return splatRadius_; }
    /// How far the splats stand off the surface, outward (after object()).
    double mapOffset() const { return 0.004 * length_; }

    static constexpr int kMapSamples = 3000;

private:
    std::shared_ptr<const scene::TriangleMesh> lengthMesh_;  ///< held: an address may be reused
    quality::Vec3 lengthCom_ = quality::Vec3::Constant(std::numeric_limits<double>::quiet_NaN());
    double length_ = 0.0;
    std::shared_ptr<const scene::MeshTree> tree_;
    std::shared_ptr<const scene::TriangleMesh> treeMesh_;
    std::shared_ptr<const std::vector<quality::SurfacePoint>> samples_;
    std::shared_ptr<const scene::TriangleMesh> samplesMesh_;
    int samplesCount_ = 0;
    float splatRadius_ = 0.0f;
};

}  // namespace trigrasp::widgets
