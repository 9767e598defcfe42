#include "grasp/GraspModel.h"

#include <Eigen/Geometry>
#include <charconv>
#include <cmath>
#include <sstream>

namespace trigrasp::grasp {
namespace {

void requireFinite(const Vec3& v, const std::string& field) {
    if (!v.allFinite())
        throw InputError(Text(TG_TEXT("trigrasp::grasp", "%1: expected finite numbers, got %2"),
                              {field, formatVector(v)}));
}

Vec3 unitNormal(const Vec3& n, const std::string& field) {
    requireFinite(n, field);
    const double len = n.stableNorm();
    const Vec3 unit = n / len;
    if (!(len > 0.0) || !unit.allFinite())
        throw InputError(Text(TG_TEXT("trigrasp::grasp", "%1: expected a non-zero vector, got %2"),
                              {field, formatVector(n)}));
    return unit;
}

}  // namespace

std::string formatSignificant(double v) {
    std::ostringstream s;
    s << v;
    return s.str();
}

std::string formatNumber(double v) {
    char buf[32];
    const auto r = std::to_chars(buf, buf + sizeof buf, v);
    return std::string(buf, r.ptr);
}

std::string formatVector(const Vec3& v) {
    // Appended in place: GCC 12 at -O3 warns (-Wrestrict) on "[" + std::string&&.
    std::string out = "[";
    out.append(formatNumber(v.x()))
        .append(", ")
        .append(formatNumber(v.y()))
        .append(", ")
        .append(formatNumber(v.z()));
    return out.append("]");
}

double triangleShape(const Triple& p) {
    const Vec3 a = p[1] - p[0], b = p[2] - p[0], c = p[2] - p[1];
    const double longest = std::max({a.stableNorm(), b.stableNorm(), c.stableNorm()});
    if (!(longest > 0.0)) return 0.0;
    // The edges scaled to the longest one first: no square or product under-
    // or overflows at any scale a double holds (the area of an equilateral
    // triangle 1e-80 m across came out as 0, so it was called collinear).
    return (a / longest).cross(b / longest).norm();
}

void checkNonCollinear(const Triple& p, const char* field) {
    const double shape = triangleShape(p);
    if (!std::isfinite(shape))
        throw InputError(Text(TG_TEXT("trigrasp::grasp",
                                      "%1: expected points whose distances a double can hold, got "
                                      "points too far apart (their squared distances overflow)"),
                              {std::string(field)}));
    if (!(shape > kMinTriangleShape))
        //: %2 and %3 are numbers; 2*area/longest_edge^2 is a formula, keep it as it is.
        throw InputError(Text(
            TG_TEXT("trigrasp::grasp",
                    "%1: expected three non-collinear, distinct points, got collinear "
                    "or coincident ones (2*area/longest_edge^2 = %2, needs > %3)"),
            {std::string(field), formatSignificant(shape), formatSignificant(kMinTriangleShape)}));
}

void checkGraspSize(const Triple& p, const char* field) {
    const double longest = std::max(
        {(p[1] - p[0]).stableNorm(), (p[2] - p[0]).stableNorm(), (p[2] - p[1]).stableNorm()});
    if (!(longest >= kMinGraspSize && longest <= kMaxGraspSize))
        throw InputError(
            Text(TG_TEXT("trigrasp::grasp",
                         "%1: expected points between %2 and %3 m apart, got a longest "
                         "distance of %4 m"),
                 {std::string(field), formatSignificant(kMinGraspSize),
                  formatSignificant(kMaxGraspSize), formatSignificant(longest)}));
}

Triple validatedNormals(const GraspSpec& spec) {
    const double mu0 = spec.friction.mu0, sf = spec.friction.safetyFactor;
    if (!std::isfinite(mu0) || !(mu0 > 0.0))
        throw InputError(
            Text(TG_TEXT("trigrasp::grasp", "%1: expected a finite number > 0, got %2"),
                 {std::string("friction.mu0"), formatNumber(mu0)}));
    if (!std::isfinite(sf) || !(sf > 0.0 && sf < 1.0))
        throw InputError(Text(TG_TEXT("trigrasp::grasp", "%1: expected a number in (0, 1), got %2"),
                              {std::string("friction.safety_factor"), formatNumber(sf)}));
    if (spec.maxForceNewton)
        for (int j = 0; j < 3; ++j) {
            const double f = (*spec.maxForceNewton)[j];
            if (!std::isfinite(f) || !(f > 0.0))
                throw InputError(
                    Text(TG_TEXT("trigrasp::grasp", "%1: expected a finite force > 0 N, got %2"),
                         {"max_force[" + std::to_string(j) + "]", formatNumber(f)}));
        }
    Triple normals;
    for (int j = 0; j < 3; ++j) {
        const std::string base = "contacts[" + std::to_string(j) + "]";
        requireFinite(spec.contacts[j].position, base + ".position");
        normals[j] = unitNormal(spec.contacts[j].normalInward, base + ".normal");
    }
    checkNonCollinear(contactPositions(spec), "contacts");
    checkGraspSize(contactPositions(spec), "contacts");
    return normals;
}

Triple contactPositions(const GraspSpec& spec) {
    return {spec.contacts[0].position, spec.contacts[1].position, spec.contacts[2].position};
}

GraspMatrix graspMatrix(const Triple& p) {
    GraspMatrix w = GraspMatrix::Zero();
    for (int j = 0; j < 3; ++j) {
        w.block<3, 3>(0, 3 * j).setIdentity();
        const Vec3& r = p[j];
        w.block<3, 3>(3, 3 * j) << 0, -r.z(), r.y(), r.z(), 0, -r.x(), -r.y(), r.x(), 0;
    }
    return w;
}

NullBasis nullBasis(const Triple& p) {
    NullBasis n = NullBasis::Zero();
    n.block<3, 1>(0, 0) = p[1] - p[0];
    n.block<3, 1>(3, 0) = p[0] - p[1];
    n.block<3, 1>(0, 1) = p[2] - p[0];
    n.block<3, 1>(6, 1) = p[0] - p[2];
    n.block<3, 1>(3, 2) = p[2] - p[1];
    n.block<3, 1>(6, 2) = p[1] - p[2];
    return n;
}

Triple internalForces(const NullBasis& n, const Vec3& lambda) {
    const Eigen::Matrix<double, 9, 1> f = n * lambda;
    return {f.segment<3>(0), f.segment<3>(3), f.segment<3>(6)};
}

double equalityObjective(const Triple& fg) {
    const double a = fg[0].norm(), b = fg[1].norm(), c = fg[2].norm();
    return (a - b) * (a - b) + (a - c) * (a - c);
}

double coneMargin(const Vec3& f, const Vec3& n, double c) {
    const double fn = f.dot(n);
    return c * fn - (f - fn * n).norm();
}

}  // namespace trigrasp::grasp
