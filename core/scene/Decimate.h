// A coarser copy of a triangle mesh for drawing while the user drags
// (docs/meshes.md, "Drag-time level of detail"): vertex clustering on a
// uniform grid, each cluster's vertex placed where its triangles' planes
// meet best (the quadric error minimum, kept inside the cluster's cell), so
// every vertex of the copy lies within one cell diagonal of the surface and
// flat faces and sharp edges stay where they are. Computed once per mesh.
#pragma once

#include <cstddef>

#include "scene/Mesh.h"

namespace trigrasp::scene {

struct Decimated {
    MeshPtr mesh;  ///< the coarser copy (or the input itself when it is small enough)
    double cellSize =
        0;  ///< grid spacing, m: the copy's vertices are within sqrt(3) of it of the surface
};

/// A copy with about TARGETTRIANGLES triangles (at most 1.25 times as many),
/// winding kept; MESH itself when it has no more than that. The copy is
/// watertight when MESH is (it is drawn, not measured: for culling only).
Decimated decimate(const MeshPtr& mesh, std::size_t targetTriangles);

}  // namespace trigrasp::scene
