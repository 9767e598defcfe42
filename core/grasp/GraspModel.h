// The grasp model (docs/algorithm.md section 1): validation at the door, grasp
// matrix W and the internal-force basis N1..N3.
#pragma once

#include <Eigen/Core>

#include "grasp/GraspTypes.h"

namespace trigrasp::grasp {

using GraspMatrix = Eigen::Matrix<double, 6, 9>;
using NullBasis = Eigen::Matrix<double, 9, 3>;

/// Throws InputError naming the field when the spec is not usable:
/// non-finite numbers, zero normals, mu0 <= 0, sf outside (0, 1), bad force
/// limits, collinear or coincident contacts. Returns unit inward normals.
Triple validatedNormals(const GraspSpec& spec);

/// Points whose triangle is thinner than this (twice the area over the
/// squared longest edge) are collinear for the model: W W^T then has a
/// condition number above ~1e12 and forces would lose most of their digits.
inline constexpr double kMinTriangleShape = 1e-6;

/// Throws InputError("<field>: expected three non-collinear ...") when the
/// points are collinear or coincident (dimensionless test on the triangle).
void checkNonCollinear(const Triple& points, const char* field);

/// The contacts' longest distance lies in this range (metres): the squares
/// and products of lengths in the per-frame path (lengths to the fourth
/// power) stay inside the double range, and the pipeline is tested at both
/// ends (tst_grasp_tracker::scaleFreeUntilTheDoubleRange).
inline constexpr double kMinGraspSize = 1e-70, kMaxGraspSize = 1e70;

/// Throws InputError("<field>: expected points between ...") when the
/// longest distance of the points is outside [kMinGraspSize, kMaxGraspSize].
void checkGraspSize(const Triple& points, const char* field);

/// Twice the triangle area over the squared longest edge: 0 for collinear,
/// sqrt(3)/2 for equilateral points. Scale free.
double triangleShape(const Triple& points);

GraspMatrix graspMatrix(const Triple& points);
NullBasis nullBasis(const Triple& points);

/// Fg = N lambda, one force per finger.
Triple internalForces(const NullBasis& n, const Vec3& lambda);

/// Eq 8: (|fg1|-|fg2|)^2 + (|fg1|-|fg3|)^2.
double equalityObjective(const Triple& fg);

/// Cone margin c (f.n) - |f_t| in newtons.
double coneMargin(const Vec3& f, const Vec3& n, double c);

/// Contact positions as a Triple.
Triple contactPositions(const GraspSpec& spec);

}  // namespace trigrasp::grasp
