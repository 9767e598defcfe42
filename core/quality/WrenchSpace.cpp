#include "quality/WrenchSpace.h"

#include <Eigen/SVD>
#include <cmath>
#include <optional>

#include "quality/FrictionCone.h"
#include "quality/MinkowskiEpsilon.h"
#include "quality/UnionEpsilon.h"

namespace trigrasp::quality {

double characteristicLength(const std::vector<Vec3>& vertices, const Vec3& c) {
    double d2 = 0.0;
    for (const Vec3& v : vertices) d2 = std::max(d2, (v - c).squaredNorm());
    return std::sqrt(d2);
}

namespace {

void checkVector(const Vec3& v, const char* field, int contact, bool nonZero) {
    if (!v.allFinite() || (nonZero && v.squaredNorm() == 0.0))
        throw grasp::InputError(Text(
            nonZero
                ? TG_TEXT("trigrasp::quality",
                          "contact %1 %2: expected a finite non-zero vector, got %3")
                : TG_TEXT("trigrasp::quality", "contact %1 %2: expected a finite vector, got %3"),
            {std::to_string(contact), std::string(field), grasp::formatVector(v)}));
}

void checkPositive(double v, const char* field) {
    if (!(v > 0.0) || !std::isfinite(v))
        throw grasp::InputError(
            Text(TG_TEXT("trigrasp::quality", "%1: expected a positive finite number, got %2"),
                 {std::string(field), grasp::formatNumber(v)}));
}

}  // namespace

void checkWrenchGrasp(const WrenchGrasp& g) {
    for (int i = 0; i < 3; ++i) {
        checkVector(g.contacts[i].position, "position", i + 1, false);
        checkVector(g.contacts[i].normalInward, "normal", i + 1, true);
    }
    if (!g.centerOfMass.allFinite())
        throw grasp::InputError(
            Text(TG_TEXT("trigrasp::quality", "centre of mass: expected a finite vector, got %1"),
                 {grasp::formatVector(g.centerOfMass)}));
    checkPositive(g.mu, "mu");
    checkPositive(g.characteristicLength, "characteristic length");
    checkEdges(g.edges);
}

WrenchSpace::WrenchSpace() { l1_.reserve(6 * 3 * kMaxEdges); }

void WrenchSpace::buildEdges(const WrenchGrasp& g, WrenchQuality& q) {
    const int m = g.edges;
    l1_.resize(static_cast<std::size_t>(6 * 3 * m));
    std::array<Vec3, kMaxEdges> edges;
    for (int i = 0; i < 3; ++i) {
        const Vec3 n = g.contacts[i].normalInward.normalized();
        q.firstEdgeTangent[i] = firstEdgeTangent(n);
        coneEdges(n, q.firstEdgeTangent[i], g.mu, m, edges.data());
        for (int j = 0; j < m; ++j) {
            const Wrench6 w = contactWrench(edges[j], g.contacts[i].position, g.centerOfMass,
                                            g.characteristicLength);
            Eigen::Map<Wrench6>(l1_.data() + 6 * (i * m + j)) = w;
        }
    }
}

ContactPolygon contactPolygon(const Vec3& position, const Vec3& normal, double mu, const Vec3& c,
                              double length) {
    const Vec3 n = normal.normalized(), t1 = firstEdgeTangent(n), t2 = n.cross(t1);
    return {contactWrench(n, position, c, length), contactWrench(mu * t1, position, c, length),
            contactWrench(mu * t2, position, c, length)};
}

ConePolygons conePolygons(const WrenchGrasp& g) {
    ConePolygons polygons;
    polygons.m = g.edges;
    for (int i = 0; i < 3; ++i) {
        const ContactPolygon p = contactPolygon(g.contacts[i].position, g.contacts[i].normalInward,
                                                g.mu, g.centerOfMass, g.characteristicLength);
        polygons.a[i] = p.a;
        polygons.b[i] = p.b;
        polygons.c[i] = p.c;
    }
    return polygons;
}

double WrenchSpace::epsilonLinf(const WrenchGrasp& g) {
    const ConePolygons polygons = conePolygons(g);
    if (const auto d = minkowskiInsideDistance(polygons))
        return *d > kForceClosureTolerance ? *d : 0.0;
    return epsilonLinfHull(g.edges);
}

double WrenchSpace::epsilonLinfHull(int m) {
    buildSums(m);
    const HullResult h = hull_.compute(linf_.data(), static_cast<int>(linf_.size() / 6), false);
    return h.fullDimensional && h.insideDistance > kForceClosureTolerance ? h.insideDistance : 0.0;
}

void WrenchSpace::buildSums(int m) {
    // The Minkowski sum of the three contacts' edge sets: every sum of one
    // edge wrench per contact (m^3 points).
    const auto n = static_cast<std::size_t>(m) * m * m;
    linf_.resize(6 * n);
    std::size_t k = 0;
    for (int a = 0; a < m; ++a)
        for (int b = 0; b < m; ++b)
            for (int c = 0; c < m; ++c, ++k)
                Eigen::Map<Wrench6>(linf_.data() + 6 * k) =
                    Eigen::Map<const Wrench6>(l1_.data() + 6 * a) +
                    Eigen::Map<const Wrench6>(l1_.data() + 6 * (m + b)) +
                    Eigen::Map<const Wrench6>(l1_.data() + 6 * (2 * m + c));
}

WrenchQuality WrenchSpace::evaluate(const WrenchGrasp& g, const MeasureSet& which) {
    checkWrenchGrasp(g);
    WrenchQuality q;
    buildEdges(g, q);
    const int m = g.edges;
    // Epsilon alone from the candidate facet normals (UnionEpsilon.h); the
    // volume, and positions that are not general, by Qhull.
    const std::optional<double> fast =
        which.epsilonL1 && !which.volume ? unionInsideDistance(conePolygons(g)) : std::nullopt;
    if (fast) {
        q.forceClosure = *fast > kForceClosureTolerance;
        q.epsilonL1 = q.forceClosure ? *fast : 0.0;
    } else if (which.epsilonL1 || which.volume) {
        const HullResult h = hull_.compute(l1_.data(), 3 * m, which.volume);
        q.forceClosure = h.fullDimensional && h.insideDistance > kForceClosureTolerance;
        q.epsilonL1 = q.forceClosure ? h.insideDistance : 0.0;
        q.gwsVolume = h.volume;
    }
    if (which.epsilonLinf) q.epsilonLinf = epsilonLinf(g);
    if (which.gramian) graspMatrixSingularValues(g, q.sigmaMin, q.isotropy);
    return q;
}

void graspMatrixSingularValues(const WrenchGrasp& g, double& sigmaMin, double& isotropy) {
    Eigen::Matrix<double, 6, 9> G = Eigen::Matrix<double, 6, 9>::Zero();
    for (int i = 0; i < 3; ++i) {
        const Vec3 r = (g.contacts[i].position - g.centerOfMass) / g.characteristicLength;
        G.block<3, 3>(0, 3 * i).setIdentity();
        G.block<3, 3>(3, 3 * i) << 0, -r.z(), r.y(), r.z(), 0, -r.x(), -r.y(), r.x(), 0;
    }
    // The singular values of G are the square roots of the eigenvalues of G G^T (6 x 6).
    const Eigen::JacobiSVD<Eigen::Matrix<double, 6, 9>> svd(G);
    const auto& s = svd.singularValues();
    sigmaMin = s[5];
    isotropy = s[0] > 0.0 ? s[5] / s[0] : 0.0;
}

}  // namespace trigrasp::quality
