// Volumes, centres of mass and inertias against closed forms. Tessellated
// shapes are bounded by the solids they contain and are contained in: an
// inscribed polygon/polyhedron lies between its inner and outer solid, and
// volume and inertia about the common centre are monotone under inclusion.
#include <QtTest>
#include <numbers>

#include "TestMeshes.h"
#include "scene/MassProperties.h"
#include "scene/MeshCleanup.h"

using namespace trigrasp::scene;
using trigrasp::scene::test::Soup;

namespace {

TriangleMesh meshOf(const Soup& s) {
    CleanupReport r;
    return cleanupMesh(RawMesh{s.v, s.t}, r);
}

constexpr double pi = std::numbers::pi;

}  // namespace

class TestMassProperties : public QObject {
    Q_OBJECT
private slots:
    void boxIsExact() {
        const Eigen::Vector3d size(0.06, 0.05, 0.10);
        TriangleMesh m = meshOf(test::box(size));
        for (auto& v : m.vertices) v += Eigen::Vector3d(0.2, -0.1, 0.05);  // off the origin
        finishMesh(m);
        const MassProperties p = computeMassProperties(m);
        const double V = size.prod();
        QVERIFY(p.watertight);
        QVERIFY(p.warnings.empty());
        // Double arithmetic over 12 triangles: rounding ~1e-16 relative per term.
        QVERIFY(std::abs(p.volume - V) < 1e-13);
        QVERIFY((p.centerOfMass - Eigen::Vector3d(0.2, -0.1, 0.05)).norm() < 1e-14);
        const Eigen::Vector3d I = V / 12.0 *
                                  Eigen::Vector3d(size.y() * size.y() + size.z() * size.z(),
                                                  size.x() * size.x() + size.z() * size.z(),
                                                  size.x() * size.x() + size.y() * size.y());
        QVERIFY((p.inertiaUnitDensity - Eigen::Matrix3d(I.asDiagonal())).norm() < 1e-12 * I.norm());
        QVERIFY(std::abs(p.inertia(600.0)(2, 2) - 600.0 * I.z()) < 1e-12);
    }

    void cylinderWithinTessellationBounds() {
        const double R = 0.035, H = 0.12;
        const int n = 64;
        const MassProperties p = computeMassProperties(meshOf(test::cylinder(R, H, n)));
        // The prism over the inscribed n-gon has exactly this volume.
        const double prism = 0.5 * n * R * R * std::sin(2 * pi / n) * H;
        QVERIFY(std::abs(p.volume - prism) < 1e-12 * prism);
        const double rIn = R * std::cos(pi / n);  // the n-gon contains this circle
        auto V = [&](double r) { return pi * r * r * H; };
        QVERIFY(V(rIn) <= p.volume && p.volume <= V(R));
        QVERIFY((p.centerOfMass - Eigen::Vector3d(0, 0, H / 2)).norm() < 1e-14);
        auto Izz = [&](double r) { return 0.5 * V(r) * r * r; };
        auto Ixx = [&](double r) { return V(r) * (3 * r * r + H * H) / 12.0; };
        const Eigen::Matrix3d& I = p.inertiaUnitDensity;
        QVERIFY(Izz(rIn) <= I(2, 2) && I(2, 2) <= Izz(R));
        QVERIFY(Ixx(rIn) <= I(0, 0) && I(0, 0) <= Ixx(R));
        QVERIFY(Ixx(rIn) <= I(1, 1) && I(1, 1) <= Ixx(R));
        QVERIFY(std::abs(I(0, 1)) < 1e-12 * I(0, 0));
        // The band is narrow: 1 - cos^2(pi/64) = 0.24 % of the volume.
        QVERIFY((V(R) - V(rIn)) / V(R) < 0.0025);
    }

    void sphereWithinTessellationBounds() {
        const double R = 0.04;
        const TriangleMesh m = meshOf(test::uvSphere(R, 48, 24));
        const MassProperties p = computeMassProperties(m);
        // All vertices lie on the sphere, so the convex mesh is inside it and
        // contains the ball of radius = its smallest face-plane distance.
        double rIn = R;
        for (std::size_t t = 0; t < m.triangles.size(); ++t)
            rIn = std::min(rIn, std::abs(m.faceNormal(t).dot(m.vertices[m.triangles[t][0]])));
        auto V = [](double r) { return 4.0 / 3.0 * pi * r * r * r; };
        auto I = [](double r) { return 8.0 / 15.0 * pi * std::pow(r, 5); };
        QVERIFY(V(rIn) <= p.volume && p.volume <= V(R));
        for (int k = 0; k < 3; ++k)
            QVERIFY(I(rIn) <= p.inertiaUnitDensity(k, k) && p.inertiaUnitDensity(k, k) <= I(R));
        QVERIFY(p.centerOfMass.norm() < 1e-14);
        qInfo("sphere 48x24: volume %.4f %% below the sphere, bound %.4f %%",
              100 * (1 - p.volume / V(R)), 100 * (1 - V(rIn) / V(R)));
    }

    void openMeshWarns() {
        Soup s = test::box({0.1, 0.1, 0.1});
        s.t.pop_back();
        const MassProperties p = computeMassProperties(meshOf(s));
        QVERIFY(!p.watertight);
        QVERIFY(!p.warnings.empty());
        QVERIFY(QString::fromStdString(p.warnings.front().english()).contains("not closed"));
    }

    void weightWrenchFollowsTheConvention() {
        const Eigen::Vector3d com(0.01, 0.0, 0.06), g(0, 0, -9.81);
        const auto w = weightWrench(0.4, com, g);
        QVERIFY((w.head<3>() - Eigen::Vector3d(0, 0, 0.4 * 9.81)).norm() < 1e-12);
        QVERIFY((w.tail<3>() - Eigen::Vector3d(0, -0.01 * 0.4 * 9.81, 0)).norm() < 1e-12);
        trigrasp::grasp::Wrench user;
        user << 1, 2, 3, 4, 5, 6;
        QVERIFY((weightWrench(0.4, com, g, user) - w - user).norm() < 1e-12);
    }

    void massFromDensityOrMass() {
        MassProperties p;
        p.volume = 0.001;
        ObjectDesc o;
        QCOMPARE(objectMass(o, p), 1.0);  // default density, water
        o.densityKgPerM3 = 600;
        QCOMPARE(objectMass(o, p), 0.6);
        o.massKg = 0.25;
        QCOMPARE(objectMass(o, p), 0.25);
    }
};

QTEST_APPLESS_MAIN(TestMassProperties)
#include "tst_mass_properties.moc"
