// Random grasps for the quality suites and their translation to the
// reference implementation's input.
#pragma once

#include <random>

#include "ReferenceHull.h"
#include "quality/FrictionCone.h"
#include "quality/QualityTypes.h"

namespace trigrasp::quality::test {

/// Contacts on a unit sphere about a random centre of mass, normals towards
/// it tilted by up to 0.4 rad-ish, friction 0.2..1.2; some in force closure, some not.
inline WrenchGrasp randomGrasp(std::mt19937& rng, int edges = kDefaultEdges) {
    std::uniform_real_distribution<double> u(-1.0, 1.0), mu(0.2, 1.2);
    WrenchGrasp g;
    g.centerOfMass = 0.1 * Vec3(u(rng), u(rng), u(rng));
    g.mu = mu(rng);
    g.edges = edges;
    g.characteristicLength = 1.0 + 0.5 * u(rng);
    for (auto& c : g.contacts) {
        Vec3 d(u(rng), u(rng), u(rng));
        d.normalize();
        c.position = d;
        c.normalInward = (-d + 0.4 * Vec3(u(rng), u(rng), u(rng))).normalized();
    }
    return g;
}

/// Contacts about 120 degrees apart around the z axis, normals towards the
/// axis tilted a little, friction 0.4..1: unit pushes that can cancel.
inline WrenchGrasp spreadGrasp(std::mt19937& rng, int edges = kDefaultEdges) {
    std::uniform_real_distribution<double> u(-1.0, 1.0), mu(0.4, 1.0);
    WrenchGrasp g;
    g.mu = mu(rng);
    g.edges = edges;
    g.centerOfMass = 0.05 * Vec3(u(rng), u(rng), u(rng));
    g.characteristicLength = 1.2;
    for (int i = 0; i < 3; ++i) {
        const double a = 2.0 * 3.14159265358979 * i / 3 + 0.2 * u(rng);
        const Vec3 p(std::cos(a), std::sin(a), 0.2 * u(rng));
        g.contacts[i] = {
            p, (-Vec3(p.x(), p.y(), 0) + 0.15 * Vec3(u(rng), u(rng), u(rng))).normalized()};
    }
    return g;
}

inline reference::RefGrasp toReference(const WrenchGrasp& g, const std::array<Vec3, 3>& tangents) {
    reference::RefGrasp r;
    for (int i = 0; i < 3; ++i) {
        r.p[i] = g.contacts[i].position;
        r.n[i] = g.contacts[i].normalInward.normalized();
        r.t1[i] = tangents[i];
    }
    r.c = g.centerOfMass;
    r.mu = g.mu;
    r.length = g.characteristicLength;
    r.m = g.edges;
    return r;
}

}  // namespace trigrasp::quality::test
