// An independent implementation of the wrench-space measures for the tests,
// sharing nothing with core/quality but the definitions of docs/quality.md:
// facets by brute force over every set of d points (no Qhull), the
// L-infinity epsilon from the support function of the Minkowski sum over
// every direction normal to five polygon edges, the volume by the divergence
// theorem recursively over the facets, sigma_min from the eigenvalues of
// G G^T. Slow (C(24, 6) hyperplanes) and exact.
#pragma once

#include <Eigen/Core>
#include <array>
#include <vector>

namespace trigrasp::quality::reference {

using VecX = Eigen::VectorXd;

struct RefGrasp {
    std::array<Eigen::Vector3d, 3> p, n, t1;  ///< positions, unit inward normals, first tangents
    Eigen::Vector3d c = Eigen::Vector3d::Zero();
    double mu = 0.5, length = 1.0;
    int m = 8;
};

/// The m edge wrenches of each contact, contact by contact.
std::vector<Eigen::Matrix<double, 6, 1>> edgeWrenches(const RefGrasp& g);

/// min over the hull's facets of the origin's signed distance inside (> 0:
/// the origin is strictly inside); -inf when the points span less than 6-D.
double insideDistanceL1(const RefGrasp& g);
/// The same for the Minkowski sum of the three contacts' edge sets.
double insideDistanceLinf(const RefGrasp& g);
/// The d-dimensional volume of the hull of POINTS (all of dimension d).
double hullVolume(const std::vector<VecX>& points);
double sigmaMin(const RefGrasp& g, double* isotropy);

}  // namespace trigrasp::quality::reference
