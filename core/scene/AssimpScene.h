// Internal: every triangle of an imported assimp scene, in the root frame.
#pragma once

#include "scene/MeshCleanup.h"

struct aiScene;

namespace trigrasp::scene {

struct CollectCounts {
    std::size_t otherPrimitives = 0;  ///< points and lines, ignored
    std::size_t badIndices = 0;       ///< triangles pointing past their mesh's vertices, dropped
};

/// Appends each mesh once per node that references it, transformed by the
/// node's world matrix (mirroring matrices keep the winding outward).
void collectTriangles(const aiScene& scene, RawMesh& out, CollectCounts& counts);

}  // namespace trigrasp::scene
