// Collisions: object in the table, finger through the object, finger into
// the table, object against a box, and a clear grasp; the exact primitives
// against sampling, the exact method against Bullet's, a buried finger, a
// box inside, outside and across the wall.
#include <QtTest>
#include <random>

#include "TestMeshes.h"
#include "scene/CollisionWorld.h"
#include "scene/Distance.h"
#include "scene/MeshCleanup.h"
#include "scene/RayPicker.h"

using namespace trigrasp::scene;
namespace t = trigrasp::scene::test;

class TestCollision : public QObject {
    Q_OBJECT
    BulletMeshPtr can_;
    Scene scene_;

    static bool has(const std::vector<CollisionPair>& pairs, BodyId a, BodyId b,
                    double* depth = nullptr) {
        for (const auto& p : pairs)
            if ((p.a == a && p.b == b) || (p.a == b && p.b == a)) {
                if (depth) *depth = p.depth;
                return true;
            }
        return false;
    }

private slots:
    void initTestCase() {
        CleanupReport r;
        auto mesh = std::make_shared<TriangleMesh>(cleanupMesh(
            RawMesh{t::cylinder(0.035, 0.12, 64).v, t::cylinder(0.035, 0.12, 64).t}, r));
        can_ = std::make_shared<BulletMesh>(mesh);
        const RayPicker picker(can_);
        const auto c = autoPlaceContacts(picker, {0, 0, 0.06}, Eigen::Vector3d::UnitZ(), 0.05);
        for (int k = 0; k < 3; ++k) scene_.contacts[k] = c[k];
    }

    void clearGraspHasNoPairs() {
        CollisionWorld world(can_, scene_.environment, scene_.fingers);
        const auto& pairs = world.query(Eigen::Isometry3d::Identity(),
                                        fingerPoses(scene_, Eigen::Isometry3d::Identity()));
        for (const auto& p : pairs)
            qInfo("%s - %s %.6f", describe(p.a).c_str(), describe(p.b).c_str(), p.depth);
        QVERIFY(pairs.empty());
    }

    void movedGraspStaysClear() {
        CollisionWorld world(can_, scene_.environment, scene_.fingers);
        Eigen::Isometry3d pose = Eigen::Isometry3d::Identity();
        pose.translation() = Eigen::Vector3d(0.1, -0.05, 0.03);
        pose.linear() =
            Eigen::AngleAxisd(0.4, Eigen::Vector3d(1, 2, 3).normalized()).toRotationMatrix();
        QVERIFY(world.query(pose, fingerPoses(scene_, pose)).empty());
    }

    void objectInTheTable() {
        CollisionWorld world(can_, scene_.environment, scene_.fingers);
        Eigen::Isometry3d pose = Eigen::Isometry3d::Identity();
        pose.translation().z() = -0.01;
        const auto& pairs = world.query(pose, fingerPoses(scene_, Eigen::Isometry3d::Identity()));
        double depth = 0;
        QVERIFY(has(pairs, {BodyKind::Object, 0}, {BodyKind::Table, 0}, &depth));
        QVERIFY(std::abs(depth - 0.01) < 1e-12);  // lowest vertex, exact
    }

    void fingerThroughTheObject() {
        CollisionWorld world(can_, scene_.environment, scene_.fingers);
        auto fingers = fingerPoses(scene_, Eigen::Isometry3d::Identity());
        fingers[0].tip = {0, 0, 0.06};  // on the axis: the capsule crosses the wall
        fingers[0].outward = {1, 0, 0};
        const auto& pairs = world.query(Eigen::Isometry3d::Identity(), fingers);
        double depth = 0;
        QVERIFY(has(pairs, {BodyKind::Finger, 1}, {BodyKind::Object, 0}, &depth));
        QVERIFY(depth > 0.001);
        QVERIFY(!has(pairs, {BodyKind::Finger, 2}, {BodyKind::Object, 0}));
    }

    void fingerIntoTheTable() {
        CollisionWorld world(can_, scene_.environment, scene_.fingers);
        auto fingers = fingerPoses(scene_, Eigen::Isometry3d::Identity());
        fingers[1].outward =
            Eigen::Vector3d(fingers[1].outward.x(), fingers[1].outward.y(), -1.5).normalized();
        const auto& pairs = world.query(Eigen::Isometry3d::Identity(), fingers);
        QVERIFY(has(pairs, {BodyKind::Finger, 2}, {BodyKind::Table, 0}));
    }

    void objectAgainstABox() {
        EnvironmentDesc env = scene_.environment;
        BoxDesc box;
        box.halfExtents = {0.02, 0.02, 0.02};
        box.worldFromBox.translation() =
            Eigen::Vector3d(0.0, 0.05, 0.10);  // overlaps the can's rim by 5 mm
        env.boxes.push_back(box);
        CollisionWorld world(can_, env, scene_.fingers);
        const auto& pairs = world.query(Eigen::Isometry3d::Identity(),
                                        fingerPoses(scene_, Eigen::Isometry3d::Identity()));
        double depth = 0;
        QVERIFY(has(pairs, {BodyKind::Object, 0}, {BodyKind::Box, 1}, &depth));
        QVERIFY(depth > 0.002);
    }

    void boxInsideOutsideAndAcrossTheWall_data() {
        QTest::addColumn<double>("x");  // the box's centre in the can's frame
        QTest::addColumn<double>("y");
        QTest::addColumn<double>("z");
        QTest::addColumn<bool>("colliding");
        QTest::addColumn<double>("depth");  // 0: only "more than 2 mm" is known (Bullet's)
        // Half extent 10 mm. Inside at z = 0.1: the top face is 20 mm away,
        // the wall 34.9 mm, so the depth is 10 + 20 mm.
        QTest::newRow("inside the can") << 0.0 << 0.0 << 0.1 << true << 0.03;
        QTest::newRow("outside the can") << 0.1 << 0.0 << 0.06 << false << 0.0;
        QTest::newRow("across the wall") << 0.035 << 0.0 << 0.06 << true << 0.0;
    }
    void boxInsideOutsideAndAcrossTheWall() {
        QFETCH(double, x);
        QFETCH(double, y);
        QFETCH(double, z);
        const Eigen::Vector3d centre(x, y, z);
        QFETCH(bool, colliding);
        QFETCH(double, depth);
        Eigen::Isometry3d pose =
            Eigen::Isometry3d::Identity();  // the object moved: the box follows it
        pose.translation() = Eigen::Vector3d(0.2, -0.1, 0.05);
        pose.linear() =
            Eigen::AngleAxisd(0.7, Eigen::Vector3d(1, -2, 2).normalized()).toRotationMatrix();
        EnvironmentDesc env = scene_.environment;
        env.hasTable = false;
        BoxDesc box;
        box.halfExtents = {0.01, 0.01, 0.01};
        box.worldFromBox.translation() = pose * centre;
        box.worldFromBox.linear() = pose.linear();
        env.boxes.push_back(box);
        for (auto method : {CollisionMethod::Exact, CollisionMethod::Bullet}) {
            CollisionSettings settings;
            settings.method = method;
            CollisionWorld world(can_, env, scene_.fingers, settings);
            const auto& pairs = world.query(pose, fingerPoses(scene_, pose));
            double found = 0;
            QCOMPARE(has(pairs, {BodyKind::Object, 0}, {BodyKind::Box, 1}, &found), colliding);
            if (colliding && depth > 0)
                QVERIFY2(std::abs(found - depth) < 1e-12, QByteArray::number(found, 'g', 17));
            if (colliding && depth == 0) QVERIFY(found > 0.002);
        }
    }

    void queryReusesItsBuffer() {
        CollisionWorld world(can_, scene_.environment, scene_.fingers);
        Eigen::Isometry3d pose = Eigen::Isometry3d::Identity();
        pose.translation().z() = -0.01;
        const auto fingers = fingerPoses(scene_, Eigen::Isometry3d::Identity());
        const auto* first = &world.query(pose, fingers);
        const auto* data = first->data();
        for (int i = 0; i < 10; ++i) QCOMPARE(world.query(pose, fingers).data(), data);
    }

    // ---- exact primitives against dense sampling

    void segmentTriangleDistanceMatchesSampling() {
        std::mt19937 rng(7);
        std::uniform_real_distribution<double> u(-1, 1);
        auto rv = [&] { return Eigen::Vector3d(u(rng), u(rng), u(rng)); };
        for (int trial = 0; trial < 200; ++trial) {
            const Eigen::Vector3d a = rv(), b = rv(), c = rv(), p0 = rv() * 1.5, p1 = rv() * 1.5;
            const auto st = geom::segmentTriangle(p0, p1, a, b, c);
            // The reported points lie on their sets and realise the distance.
            QVERIFY(std::abs((st.onSegment - st.onTriangle).norm() - st.distance) < 1e-12);
            double sampled = INFINITY;
            const int n = 60;
            for (int i = 0; i <= n; ++i) {
                const Eigen::Vector3d s = p0 + (p1 - p0) * (double(i) / n);
                sampled = std::min(sampled, (s - geom::closestOnTriangle(s, a, b, c)).norm());
            }
            for (int i = 0; i <= n; ++i)
                for (int j = 0; i + j <= n; ++j) {
                    const Eigen::Vector3d q =
                        a + (b - a) * (double(i) / n) + (c - a) * (double(j) / n);
                    Eigen::Vector3d s, t;
                    sampled = std::min(sampled,
                                       std::sqrt(geom::closestSegmentSegment(p0, p1, q, q, s, t)));
                }
            QVERIFY2(st.distance <= sampled + 1e-12, qPrintable(QString("trial %1").arg(trial)));
            QVERIFY2(sampled - st.distance < 0.05, qPrintable(QString("trial %1").arg(trial)));
        }
    }

    void crossingSegmentHasCoreDepth() {
        const Eigen::Vector3d a(-1, -1, 0), b(1, -1, 0), c(0, 1, 0);
        const auto st = geom::segmentTriangle({0, 0, -0.3}, {0, 0, 0.5}, a, b, c);
        QCOMPARE(st.distance, 0.0);
        QVERIFY(std::abs(st.coreDepth - 0.3) <
                1e-12);  // pushed out along the normal, the shorter way
        QVERIFY(st.onTriangle.norm() < 1e-12);
    }

    void segmentBoxDistanceMatchesSampling() {
        std::mt19937 rng(11);
        std::uniform_real_distribution<double> u(-2, 2);
        const Eigen::Vector3d lo(-0.5, -0.2, -0.7), hi(0.4, 0.3, 0.1);
        for (int trial = 0; trial < 500; ++trial) {
            const Eigen::Vector3d p0(u(rng), u(rng), u(rng)), p1(u(rng), u(rng), u(rng));
            const double d2 = geom::segmentBoxDistanceSquared(p0, p1 - p0, lo, hi);
            double sampled = INFINITY;
            for (int i = 0; i <= 2000; ++i) {
                const Eigen::Vector3d s = p0 + (p1 - p0) * (i / 2000.0);
                sampled = std::min(sampled, (s - s.cwiseMax(lo).cwiseMin(hi)).squaredNorm());
            }
            QVERIFY(d2 <= sampled + 1e-12);
            QVERIFY(std::sqrt(sampled) - std::sqrt(d2) < 3e-3);
        }
    }

    void lowestVertexMatchesAScan() {
        const MeshTree& tree = can_->tree();
        const auto& verts = can_->mesh().vertices;
        std::mt19937 rng(3);
        std::normal_distribution<double> g;
        for (int trial = 0; trial < 300; ++trial) {
            Eigen::RowVector3d dir(g(rng), g(rng), g(rng));
            if (trial % 3 == 0) dir = Eigen::RowVector3d(0, 0, 1);  // ties: a whole face is lowest
            double lowest = INFINITY;
            std::uint32_t at = 0;
            for (std::uint32_t i = 0; i < verts.size(); ++i)
                if (dir.dot(verts[i]) < lowest) lowest = dir.dot(verts[i]), at = i;
            double value = 0;
            std::uint32_t vertex = 0;
            QVERIFY(tree.lowestBelow(dir, INFINITY, value, vertex));
            QCOMPARE(value, lowest);
            QCOMPARE(vertex, at);
            QVERIFY(!tree.lowestBelow(dir, lowest, value,
                                      vertex));  // nothing strictly below the lowest
        }
    }

    void pointInsideByParity() {
        const MeshTree& tree = can_->tree();
        QVERIFY(tree.contains({0.0, 0.0, 0.06}));
        QVERIFY(tree.contains({0.03, 0.01, 0.001}));
        QVERIFY(!tree.contains({0.0, 0.036, 0.06}));
        QVERIFY(!tree.contains({0.0, 0.0, 0.121}));
        QVERIFY(!tree.contains({0.3, 0.0, 0.06}));
    }

    // ---- the exact method gives Bullet's pairs

    void exactAgreesWithBullet() {
        EnvironmentDesc env = scene_.environment;
        BoxDesc box;
        box.halfExtents = {0.02, 0.03, 0.02};
        box.worldFromBox.translation() = Eigen::Vector3d(0.0, 0.06, 0.10);
        env.boxes.push_back(box);
        CollisionSettings bulletSettings;
        bulletSettings.method = CollisionMethod::Bullet;
        CollisionWorld exact(can_, env, scene_.fingers),
            bullet(can_, env, scene_.fingers, bulletSettings);
        std::mt19937 rng(5);
        std::uniform_real_distribution<double> u(-1, 1);
        int compared = 0, colliding = 0, deeper = 0, extra = 0, buried = 0;
        for (int trial = 0; trial < 400; ++trial) {
            Eigen::Isometry3d pose = Eigen::Isometry3d::Identity();
            pose.translation() =
                Eigen::Vector3d(0.01 * u(rng), 0.01 * u(rng), 0.005 * u(rng) + 0.002);
            pose.linear() =
                Eigen::AngleAxisd(0.3 * u(rng), Eigen::Vector3d(u(rng), u(rng), 1).normalized())
                    .toRotationMatrix();
            auto fingers = fingerPoses(scene_, pose);
            for (auto& f : fingers) {
                f.tip += 0.012 * Eigen::Vector3d(u(rng), u(rng), u(rng));
                f.outward =
                    (f.outward + 0.8 * Eigen::Vector3d(u(rng), u(rng), u(rng))).normalized();
            }
            const auto a = exact.query(pose, fingers);
            const auto& b = bullet.query(pose, fingers);
            // Pairs near the touching tolerance or the own-contact cut may differ by
            // Bullet's single precision and its four-point manifolds: skip those.
            auto borderline = [&](const std::vector<CollisionPair>& ps) {
                for (const auto& p : ps) {
                    if (std::abs(p.depth - 2e-4) < 2e-4) return true;
                    if (p.a.kind == BodyKind::Finger || p.b.kind == BodyKind::Finger) {
                        if (std::abs(p.depth - 0.004) < 5e-4) return true;
                    }
                }
                return false;
            };
            if (borderline(a) || borderline(b)) continue;
            ++compared;
            colliding += !a.empty();
            for (const auto& p : b) {
                double depth = 0;
                QVERIFY2(has(a, p.a, p.b, &depth),
                         qPrintable(QString("trial %1: %2 - %3 only in Bullet")
                                        .arg(trial)
                                        .arg(describe(p.a).c_str())
                                        .arg(describe(p.b).c_str())));
                // Bullet's persistent manifold merges points closer than its breaking
                // threshold (about 1 mm here) and keeps the later one, so it can report
                // a shallower finger-object depth than its deepest triangle; it never
                // reports a deeper one. Every other pair agrees to single precision.
                const bool fingerObject =
                    p.a.kind == BodyKind::Object || p.b.kind == BodyKind::Object;
                const bool isFingerObject =
                    fingerObject && (p.a.kind == BodyKind::Finger || p.b.kind == BodyKind::Finger);
                const QString depths = QString("trial %1: %2 - %3 depth %4 vs Bullet %5")
                                           .arg(trial)
                                           .arg(describe(p.a).c_str())
                                           .arg(describe(p.b).c_str())
                                           .arg(depth)
                                           .arg(p.depth);
                if (isFingerObject) {
                    deeper += depth > p.depth + 1e-5;
                    QVERIFY2(depth > p.depth - 1e-5, qPrintable(depths));
                } else {
                    QVERIFY2(std::abs(depth - p.depth) < 1e-5, qPrintable(depths));
                }
            }
            for (const auto& p : a) {
                if (has(b, p.a, p.b)) continue;
                // Only a finger-object pair whose deepest triangle Bullet's manifold merged away.
                ++extra;
                QVERIFY2(p.a.kind == BodyKind::Object && p.b.kind == BodyKind::Finger,
                         qPrintable(QString("trial %1: %2 - %3 only in the exact method")
                                        .arg(trial)
                                        .arg(describe(p.a).c_str())
                                        .arg(describe(p.b).c_str())));
            }
            // The tree finds the deepest triangle a scan of all triangles finds.
            for (const auto& p : a)
                if (p.a.kind == BodyKind::Object && p.b.kind == BodyKind::Finger) {
                    const int i = p.b.index - 1;
                    const Eigen::Isometry3d inv = pose.inverse();
                    const Eigen::Vector3d tip = inv * fingers[i].tip,
                                          out = (inv.linear() * fingers[i].outward).normalized();
                    const double r = scene_.fingers[i].capsuleRadius;
                    const Eigen::Vector3d p0 = tip + r * out,
                                          p1 = tip + (scene_.fingers[i].capsuleLength - r) * out;
                    double scan = 0, nearest = INFINITY;
                    bool crossed = false;
                    const auto& m = can_->mesh();
                    for (const auto& t : m.triangles) {
                        const auto st = geom::segmentTriangle(p0, p1, m.vertices[t[0]],
                                                              m.vertices[t[1]], m.vertices[t[2]]);
                        nearest = std::min(nearest, st.distance);
                        crossed = crossed || st.distance == 0;
                        const double d = st.distance == 0 ? r + st.coreDepth : r - st.distance;
                        if (d <= 2e-4 || ((st.onTriangle - tip).norm() < r && d < 0.5 * r))
                            continue;
                        scan = std::max(scan, d);
                    }
                    if (!crossed && can_->tree().contains(p1))
                        scan = std::max(scan, r + nearest);  // buried
                    buried += !crossed && can_->tree().contains(p1);
                    QCOMPARE(p.depth, scan);
                }
        }
        qInfo(
            "compared %d poses, %d with collisions; exact deeper than Bullet in %d pairs, %d pairs "
            "only exact, %d buried",
            compared, colliding, deeper, extra, buried);
        QVERIFY(compared > 200);
        QVERIFY(colliding > 50);
    }

    void fingerBuriedInsideIsCaught() {
        auto fingers = fingerPoses(scene_, Eigen::Isometry3d::Identity());
        FingerDesc small;
        small.capsuleRadius = 0.004;
        small.capsuleLength = 0.02;
        std::array<FingerDesc, 3> desc{small, small, small};
        fingers[0].tip = {-0.012, 0.0, 0.06};  // core from x = -0.008 to 0.008: 27 mm from the wall
        fingers[0].outward = {1, 0, 0};
        CollisionWorld world(can_, scene_.environment, desc);
        double depth = 0;
        const auto& pairs = world.query(Eigen::Isometry3d::Identity(), fingers);
        QVERIFY(has(pairs, {BodyKind::Finger, 1}, {BodyKind::Object, 0}, &depth));
        // radius + distance from the core's end to the nearest wall face (the apothem direction)
        QVERIFY(std::abs(depth - (0.004 + 0.027 * std::cos(M_PI / 64))) < 1e-9);
        CollisionSettings bulletSettings;
        bulletSettings.method = CollisionMethod::Bullet;
        CollisionWorld reference(can_, scene_.environment, desc, bulletSettings);
        QVERIFY(!has(reference.query(Eigen::Isometry3d::Identity(), fingers), {BodyKind::Finger, 1},
                     {BodyKind::Object, 0}));
    }

    void fingersAgainstEachOther() {
        auto fingers = fingerPoses(scene_, Eigen::Isometry3d::Identity());
        fingers[1].tip = fingers[0].tip + 0.01 * fingers[0].outward + Eigen::Vector3d(0, 0, 0.012);
        fingers[1].outward = fingers[0].outward;  // parallel, 12 mm apart: 4 mm overlap
        CollisionWorld world(can_, scene_.environment, scene_.fingers);
        double depth = 0;
        QVERIFY(has(world.query(Eigen::Isometry3d::Identity(), fingers), {BodyKind::Finger, 1},
                    {BodyKind::Finger, 2}, &depth));
        QVERIFY(std::abs(depth - 0.004) < 1e-12);
    }
};

QTEST_APPLESS_MAIN(TestCollision)
#include "tst_collision.moc"
