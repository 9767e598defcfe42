// Shared helpers of the grasp tests: random grasps and rigid motions.
#pragma once

#include <Eigen/Geometry>
#include <random>

#include "grasp/GraspTracker.h"

namespace trigrasp::grasp::test {

inline Mat3 randomRotation(std::mt19937& g, double maxAngle = M_PI) {
    std::uniform_real_distribution<double> u(-1, 1), a(0, maxAngle);
    Vec3 axis(u(g), u(g), u(g));
    return Eigen::AngleAxisd(a(g), axis.normalized()).toRotationMatrix();
}

inline Mat3 rotation(const Vec3& axis, double angle) {
    return Eigen::AngleAxisd(angle, axis.normalized()).toRotationMatrix();
}

/// Three contacts near the equator of a sphere of the given radius (normals
/// towards the centre, tilted a little), arbitrarily placed and oriented.
inline GraspSpec randomGrasp(std::mt19937& g, double radius = 0.05, double mu0 = -1) {
    std::uniform_real_distribution<double> u(-1, 1), m(0.5, 1.3), s(0.8, 0.95);
    GraspSpec spec;
    spec.friction.mu0 = mu0 > 0 ? mu0 : m(g);
    spec.friction.safetyFactor = s(g);
    const Mat3 place = randomRotation(g);
    const Vec3 centre(u(g) * radius * 4, u(g) * radius * 4, u(g) * radius * 4);
    for (int j = 0; j < 3; ++j) {
        const double az = 2 * M_PI * j / 3 + 0.5 * u(g), el = 0.15 * u(g);
        const Vec3 p(std::cos(az) * std::cos(el), std::sin(az) * std::cos(el), std::sin(el));
        spec.contacts[j].position = centre + place * (radius * p);
        spec.contacts[j].normalInward = place * (-p + 0.1 * Vec3(u(g), u(g), u(g)));
    }
    return spec;
}

inline Triple moved(const Triple& t, const Mat3& r, const Vec3& shift) {
    return {r * t[0] + shift, r * t[1] + shift, r * t[2] + shift};
}

inline Wrench randomWrench(std::mt19937& g, double scale = 5.0) {
    std::uniform_real_distribution<double> u(-1, 1);
    Wrench w;
    for (int i = 0; i < 3; ++i) w[i] = scale * u(g);
    for (int i = 3; i < 6; ++i) w[i] = 0.05 * scale * u(g);
    return w;
}

/// f in the cone of coefficient c around n, to a relative tolerance.
inline bool inCone(const Vec3& f, const Vec3& n, double c, double relTol) {
    const double fn = f.dot(n);
    return c * fn - (f - fn * n).norm() >= -relTol * f.norm();
}

/// A random grasp whose initial grasp is feasible.
inline GraspSpec feasibleGrasp(std::mt19937& g, double radius = 0.05, double mu0 = -1) {
    for (;;) {
        GraspSpec s = randomGrasp(g, radius, mu0);
        if (GraspTracker(s).initial().feasible) return s;
    }
}

inline double rotationError(const Mat3& a, const Mat3& b) { return (a - b).cwiseAbs().maxCoeff(); }

}  // namespace trigrasp::grasp::test
