// A hand's links against the object, the table and a box (LinkCollisions):
// a link clear of everything, a box link through the can's wall at a known
// depth, a tip resting on its own contact (not a collision) and the same tip
// pressed elsewhere (one), a link under the table, a hull buried inside the
// can, and no allocation in the query once the pairs have been met.
#include <QtTest>

#include "../support/AllocationCounter.h"
#include "TestMeshes.h"
#include "scene/LinkCollision.h"
#include "scene/MeshCleanup.h"

using namespace trigrasp::scene;
namespace t = trigrasp::scene::test;

namespace {

// The can: radius 35 mm, 120 mm tall, base on z = 0, 64 sides. Its flats lie
// inside the circle by at most r (1 - cos(pi / 64)) = 0.042 mm; Bullet works
// in single precision with the shapes' 0.1 mm margins. A depth is checked to
// 0.3 mm: above those together, far below the 5 mm the tests press in.
constexpr double kRadius = 0.035;
constexpr double kDepthTolerance = 3e-4;

Eigen::Isometry3d at(const Eigen::Vector3d& p) {
    Eigen::Isometry3d x = Eigen::Isometry3d::Identity();
    x.translation() = p;
    return x;
}

const CollisionPair* find(const std::vector<CollisionPair>& pairs, int link, BodyKind body) {
    for (const CollisionPair& p : pairs)
        if (p.a == BodyId{BodyKind::HandLink, link} && p.b.kind == body) return &p;
    return nullptr;
}

LinkShape box(int link, const Eigen::Vector3d& half) {
    LinkShape s;
    s.link = link;
    s.kind = LinkShape::Kind::Box;
    s.halfExtents = half;
    return s;
}

LinkShape sphere(int link, double r) {
    LinkShape s;
    s.link = link;
    s.kind = LinkShape::Kind::Sphere;
    s.radius = r;
    return s;
}

}  // namespace

class TestLinkCollision : public QObject {
    Q_OBJECT
    BulletMeshPtr can_;
    EnvironmentDesc env_;
    std::vector<LinkShape> shapes_;
    std::array<TipContact, 3> noTips_{};

private slots:
    void initTestCase() {
        CleanupReport r;
        const t::Soup c = t::cylinder(kRadius, 0.12, 64);
        can_ = std::make_shared<BulletMesh>(
            std::make_shared<TriangleMesh>(cleanupMesh(RawMesh{c.v, c.t}, r)));
        // Link 0: a 10 mm cube; link 1: a tip sphere of 8 mm; link 2: a hull (a 4 mm cube).
        shapes_.push_back(box(0, Eigen::Vector3d::Constant(0.005)));
        shapes_.push_back(sphere(1, 0.008));
        LinkShape hull;
        hull.link = 2;
        hull.kind = LinkShape::Kind::Hull;
        for (const Eigen::Vector3d& v : t::box(Eigen::Vector3d::Constant(0.004)).v)
            hull.points.push_back(v);
        shapes_.push_back(hull);
    }

    void clearLinksHaveNoPairs() {
        LinkCollisions world(can_, env_, shapes_);
        const std::vector<Eigen::Isometry3d> links = {at({0.2, 0, 0.05}), at({0, 0.2, 0.05}),
                                                      at({-0.2, 0, 0.05})};
        QVERIFY(world.query(Eigen::Isometry3d::Identity(), links, noTips_).empty());
    }

    void boxThroughTheWallAtItsDepth() {
        LinkCollisions world(can_, env_, shapes_);
        // The cube's inner face 5 mm inside the wall (x = r - 5 mm), on a flat's
        // middle (the polygon has a vertex at angle 0; a flat's middle at pi / 64).
        const double a = M_PI / 64, flat = kRadius * std::cos(a);
        const Eigen::Vector3d dir(std::cos(a), std::sin(a), 0);
        const std::vector<Eigen::Isometry3d> links = {at(dir * flat + Eigen::Vector3d(0, 0, 0.06)),
                                                      at({0, 0.2, 0.05}), at({-0.2, 0, 0.05})};
        // Object moved and turned: the check is in the object's frame.
        Eigen::Isometry3d pose = at({0.1, -0.05, 0.02});
        pose.linear() = Eigen::AngleAxisd(0.3, Eigen::Vector3d::UnitZ()).toRotationMatrix();
        std::vector<Eigen::Isometry3d> moved = links;
        for (auto& l : moved) l = pose * l;
        const auto& pairs = world.query(pose, moved, noTips_);
        const CollisionPair* p = find(pairs, 0, BodyKind::Object);
        QVERIFY(p);
        // Bullet measures the box against each triangle on its own: the
        // depth is the deepest triangle's, which a box wider than the
        // 3.4 mm flats leaves sideways before it is 5 mm out (3.9 mm here).
        // It is never more than the true depth, and far above the touch tolerance.
        QVERIFY2(p->depth < 0.005 + kDepthTolerance && p->depth > 0.5 * 0.005,
                 qPrintable(QString::number(p->depth)));
        QCOMPARE(int(pairs.size()), 1);
    }

    void tipOnItsOwnContactIsNoCollision() {
        LinkCollisions world(can_, env_, shapes_);
        // The sphere pressed 1 mm into the wall at a vertex of the polygon (angle 0).
        const Eigen::Vector3d contact(kRadius, 0, 0.06);
        const std::vector<Eigen::Isometry3d> links = {
            at({0.2, 0, 0.05}), at(contact + Eigen::Vector3d(0.008 - 0.001, 0, 0)),
            at({-0.2, 0, 0.05})};
        std::array<TipContact, 3> tips{};
        tips[1] = {1, contact, 0.016};
        QVERIFY(world.query(Eigen::Isometry3d::Identity(), links, tips).empty());
        // Its contact elsewhere: the same press is a collision, about 1 mm deep.
        tips[1].contactWorld = Eigen::Vector3d(-kRadius, 0, 0.06);
        const CollisionPair* p =
            find(world.query(Eigen::Isometry3d::Identity(), links, tips), 1, BodyKind::Object);
        QVERIFY(p);
        QVERIFY2(std::abs(p->depth - 0.001) < kDepthTolerance,
                 qPrintable(QString::number(p->depth)));
    }

    void linkUnderTheTable() {
        EnvironmentDesc env = env_;
        env.tableHeight = 0.01;
        LinkCollisions world(can_, env, shapes_);
        // The cube's centre at z = 7 mm: its lower face 8 mm under the table.
        const std::vector<Eigen::Isometry3d> links = {at({0.2, 0, 0.007}), at({0, 0.2, 0.05}),
                                                      at({-0.2, 0, 0.05})};
        const auto& pairs = world.query(Eigen::Isometry3d::Identity(), links, noTips_);
        const CollisionPair* p = find(pairs, 0, BodyKind::Table);
        QVERIFY(p);
        QVERIFY2(std::abs(p->depth - 0.008) < kDepthTolerance,
                 qPrintable(QString::number(p->depth)));
    }

    void hullBuriedInsideTheCan() {
        LinkCollisions world(can_, env_, shapes_);
        // The 4 mm cube 10 mm inside the axis' end: it crosses no triangle.
        const std::vector<Eigen::Isometry3d> links = {at({0.2, 0, 0.05}), at({0, 0.2, 0.05}),
                                                      at({0, 0, 0.05})};
        const CollisionPair* p =
            find(world.query(Eigen::Isometry3d::Identity(), links, noTips_), 2, BodyKind::Object);
        QVERIFY(p);
        // Deeper than its centre's distance to the wall's flats (r cos(pi/64)).
        QVERIFY(p->depth > kRadius * std::cos(M_PI / 64) - kDepthTolerance);
    }

    void degenerateShapeIsRefused() {
        std::vector<LinkShape> shapes = {box(0, Eigen::Vector3d(0.01, 0, 0.01))};
        QVERIFY_THROWS_EXCEPTION(std::invalid_argument, LinkCollisions(can_, env_, shapes));
    }

    void queryAllocatesNothing() {
        LinkCollisions world(can_, env_, shapes_);
        const double a = M_PI / 64;
        const Eigen::Vector3d dir(std::cos(a), std::sin(a), 0);
        std::vector<Eigen::Isometry3d> links = {at(dir * kRadius + Eigen::Vector3d(0, 0, 0.06)),
                                                at({0, 0.2, 0.05}), at({0, 0, 0.05})};
        world.query(Eigen::Isometry3d::Identity(), links, noTips_);  // the pairs met once
        const long before = trigrasp::test::allocations.load();
        std::size_t found = 0;
        for (int i = 0; i < 50; ++i) {
            links[0].translation().z() = 0.06 + 1e-4 * i;
            found += world.query(Eigen::Isometry3d::Identity(), links, noTips_).size();
        }
        QCOMPARE(trigrasp::test::allocations.load() - before, 0L);
        QCOMPARE(int(found), 100);  // the box in the wall and the buried hull, every frame
    }
};

QTEST_GUILESS_MAIN(TestLinkCollision)
#include "tst_link_collision.moc"
