// Turns a triangle soup into a usable TriangleMesh: welds equal positions,
// drops triangles with non-finite or coincident corners, makes the winding
// consistent across shared edges and out of the solid on closed parts
// (outward on outer shells, into the cavity on cavity shells), and reports
// what it found (boundary and non-manifold edges, what was dropped).
#pragma once

#include <cstddef>
#include <string>
#include <vector>

#include "grasp/Text.h"
#include "scene/Mesh.h"

namespace trigrasp::scene {

struct RawMesh {
    std::vector<Eigen::Vector3d> positions;
    std::vector<std::array<std::uint32_t, 3>> triangles;  ///< indices into positions
    /// Every finite position appears once already (the loader welds while it
    /// collects): cleanupMesh skips its own weld.
    bool welded = false;
};

/// Welds exactly equal positions as they are added (-0 and 0 weld); a
/// non-finite position is kept apart so the triangles using it are dropped.
class PositionWelder {
public:
    explicit PositionWelder(std::vector<Eigen::Vector3d>& out, std::size_t expectedInput = 0);
    std::uint32_t add(const Eigen::Vector3d& p);

private:
    void grow();
    std::vector<Eigen::Vector3d>& out_;
    std::vector<std::uint32_t> table_;
    std::size_t mask_ = 0;
};

struct CleanupReport {
    std::size_t inputTriangles = 0;
    std::size_t nonFiniteTriangles = 0;   ///< a corner with a NaN or infinite coordinate
    std::size_t degenerateTriangles = 0;  ///< two corners at one point, or zero area
    std::size_t boundaryEdges = 0;        ///< used by one triangle: the mesh is open
    std::size_t nonManifoldEdges = 0;     ///< used by three or more triangles
    std::size_t flippedTriangles =
        0;  ///< re-wound to agree with their neighbours / face out of the solid
    std::size_t components = 0;  ///< edge-connected parts
    std::size_t cavities = 0;    ///< closed parts inside an odd number of others: wound inward
    bool orientable = true;      ///< false when no consistent winding exists (Moebius-like)
    bool watertight() const { return boundaryEdges == 0 && nonManifoldEdges == 0 && orientable; }
    std::size_t droppedTriangles() const { return nonFiniteTriangles + degenerateTriangles; }
    /// Human-readable warnings, one per finding; empty for a clean closed mesh.
    std::vector<Text> warnings() const;
};

/// Consumes RAW. The result may have zero triangles (the caller decides).
TriangleMesh cleanupMesh(RawMesh raw, CleanupReport& report);

/// Sets boundsMin/boundsMax (smooth normals: SmoothNormals.h).
void finishMesh(TriangleMesh& mesh);

}  // namespace trigrasp::scene
