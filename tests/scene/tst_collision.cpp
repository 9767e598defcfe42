// Collisions: object in the table, finger through the object, finger into
// the table, object against a box, and a clear grasp.
#include "TestMeshes.h"
#include "scene/CollisionWorld.h"
#include "scene/MeshCleanup.h"
#include "scene/RayPicker.h"

#include <QtTest>

using namespace trigrasp::scene;
namespace t = trigrasp::scene::test;

class TestCollision : public QObject {
    Q_OBJECT
    BulletMeshPtr can_;
    Scene scene_;

    static bool has(const std::vector<CollisionPair>& pairs, BodyId a, BodyId b, double* depth = nullptr) {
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
        auto mesh = std::make_shared<TriangleMesh>(cleanupMesh(RawMesh{t::cylinder(0.035, 0.12, 64).v, t::cylinder(0.035, 0.12, 64).t}, r));
        can_ = std::make_shared<BulletMesh>(mesh);
        const RayPicker picker(can_);
        const auto c = autoPlaceContacts(picker, {0, 0, 0.06}, Eigen::Vector3d::UnitZ(), 0.05);
        for (int k = 0; k < 3; ++k) scene_.contacts[k] = c[k];
    }

    void clearGraspHasNoPairs() {
        CollisionWorld world(can_, scene_.environment, scene_.fingers);
        const auto& pairs = world.query(Eigen::Isometry3d::Identity(), fingerPoses(scene_, Eigen::Isometry3d::Identity()));
        for (const auto& p : pairs) qInfo("%s - %s %.6f", describe(p.a).c_str(), describe(p.b).c_str(), p.depth);
        QVERIFY(pairs.empty());
    }

    void movedGraspStaysClear() {
        CollisionWorld world(can_, scene_.environment, scene_.fingers);
        Eigen::Isometry3d pose = Eigen::Isometry3d::Identity();
        pose.translation() = Eigen::Vector3d(0.1, -0.05, 0.03);
        pose.linear() = Eigen::AngleAxisd(0.4, Eigen::Vector3d(1, 2, 3).normalized()).toRotationMatrix();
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
        fingers[1].outward = Eigen::Vector3d(fingers[1].outward.x(), fingers[1].outward.y(), -1.5).normalized();
        const auto& pairs = world.query(Eigen::Isometry3d::Identity(), fingers);
        QVERIFY(has(pairs, {BodyKind::Finger, 2}, {BodyKind::Table, 0}));
    }

    void objectAgainstABox() {
        EnvironmentDesc env = scene_.environment;
        BoxDesc box;
        box.halfExtents = {0.02, 0.02, 0.02};
        box.worldFromBox.translation() = Eigen::Vector3d(0.0, 0.05, 0.10);  // overlaps the can's rim by 5 mm
        env.boxes.push_back(box);
        CollisionWorld world(can_, env, scene_.fingers);
        const auto& pairs = world.query(Eigen::Isometry3d::Identity(), fingerPoses(scene_, Eigen::Isometry3d::Identity()));
        double depth = 0;
        QVERIFY(has(pairs, {BodyKind::Object, 0}, {BodyKind::Box, 1}, &depth));
        QVERIFY(depth > 0.002);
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
};

QTEST_APPLESS_MAIN(TestCollision)
#include "tst_collision.moc"
