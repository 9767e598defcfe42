// The initial grasp's internal forces written in the contact plane
// (docs/algorithm.md, "Initial grasping force"): every internal force of
// three contacts lies in their plane, so each grasp cone cuts that plane in a
// wedge, two linear inequalities in lambda. The fast solvers of eqs 8-11 and
// of the max-margin problem work on this form.
#pragma once

#include <array>

#include "grasp/GraspModel.h"

namespace trigrasp::grasp {

using Vec2 = Eigen::Vector2d;
using Mat23 = Eigen::Matrix<double, 2, 3>;

struct PlaneGrasp {
    /// lambda = scaledLambda / columns: the basis' columns scaled to unit
    /// length, so that every grasp, 1 mm or 1 km, is a problem in numbers
    /// of order 1.
    Vec3 columns = Vec3::Ones();
    NullBasis basis = NullBasis::Zero();  ///< nullBasis(positions), unscaled
    std::array<Mat23, 3> force{};         ///< f_j (plane coordinates) = force[j] * scaledLambda
    std::array<Vec2, 3>
        inPlaneNormal{};  ///< n_j projected on the plane, |.| = cos(out-of-plane angle)
    std::array<Vec2, 3> tangentAxis{};   ///< unit, perpendicular to inPlaneNormal in the plane
    std::array<double, 3> outOfPlane{};  ///< |n_j . plane normal| = sin(out-of-plane angle)
    std::array<Vec2, 3> points{};  ///< contact positions in plane coordinates (centroid origin)
    double mu = 0;                 ///< cone coefficient
    /// Rows a_k with a_k . scaledLambda >= 0 for the 6 wedge sides (2 per
    /// contact, contact k / 2); valid only when hasWedges.
    Eigen::Matrix<double, 6, 3> wedge = Eigen::Matrix<double, 6, 3>::Zero();
    bool hasWedges = false;  ///< false when a cone holds no in-plane force but 0
};

PlaneGrasp planeGrasp(const Triple& positions, const Triple& normals, double mu);

/// f_j for a scaled lambda, plane coordinates.
inline Vec2 planeForce(const PlaneGrasp& g, int j, const Vec3& scaledLambda) {
    return g.force[j] * scaledLambda;
}

/// Eq 8 over |Fg|^2 (homogeneous of degree 0) for a scaled lambda.
double equalityRatio(const PlaneGrasp& g, const Vec3& scaledLambda);

/// The scaled lambda of unit |N lambda| as the unscaled lambda of InitialGrasp.
Vec3 unscaledUnitLambda(const PlaneGrasp& g, const Vec3& scaledLambda);

}  // namespace trigrasp::grasp
