// Triangle clusters for back-face culling before the draw call. A software
// rasteriser pays for every submitted triangle in its front end (vertex
// fetch, primitive assembly, setup), culled or not; skipping whole clusters
// that face away from the eye spares that work for about half a closed mesh.
//
// Each cluster has a bounding sphere and a cone holding all its face
// normals; the test is conservative: a cluster it rejects has every triangle
// facing away from the eye, so the picture is the same as with no culling.
#pragma once

#include <Eigen/Core>
#include <cstdint>
#include <vector>

namespace trigrasp::widgets {

struct MeshCluster {
    std::uint32_t firstIndex = 0;  ///< into the reordered index list
    std::uint32_t indexCount = 0;  ///< three per triangle
    Eigen::Vector3f centre = Eigen::Vector3f::Zero();
    float radius = 0.0f;  ///< every vertex of the cluster lies within
    Eigen::Vector3f axis = Eigen::Vector3f::UnitZ();
    float cosHalfAngle = -1.0f;  ///< every face normal n has n·axis >= this
    float sinHalfAngle = 0.0f;
    bool cullable = false;  ///< false when the normals span 90 degrees or more
};

struct ClusteredMesh {
    std::vector<std::uint32_t> indices;  ///< the input triangles, reordered cluster by cluster
    std::vector<MeshCluster> clusters;
};

/// Groups triangles (three indices each into positions) by normal direction,
/// then splits each group in space until a cluster has at most maxTriangles.
ClusteredMesh clusterTriangles(const std::vector<Eigen::Vector3f>& positions,
                               const std::vector<std::uint32_t>& indices, int maxTriangles = 384);

/// True when every triangle of the cluster faces away from an eye at
/// eyeObject (same frame as the positions): no pixel of it can be front-facing.
bool clusterFacesAway(const MeshCluster& c, const Eigen::Vector3f& eyeObject);

}  // namespace trigrasp::widgets
