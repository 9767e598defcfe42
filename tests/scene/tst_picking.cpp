// Picking on known geometry: hit point, inward normal, triangle, miss; and
// the automatic three-contact placement.
#include <QtTest>
#include <numbers>

#include "BulletOf.h"
#include "TestMeshes.h"
#include "grasp/GraspTracker.h"
#include "scene/MassProperties.h"
#include "scene/RayPicker.h"

using namespace trigrasp::scene;
namespace t = trigrasp::scene::test;
using t::bulletOf;

class TestPicking : public QObject {
    Q_OBJECT
private slots:
    void hitsTheBoxFace() {
        const RayPicker picker(bulletOf(t::box({0.06, 0.05, 0.10})));
        const auto hit = picker.pick({0.1, 0.01, 0.02}, {-2, 0, 0});
        QVERIFY(hit);
        // Refined in double on the triangle Bullet found: exact to rounding.
        QVERIFY((hit->position - Eigen::Vector3d(0.03, 0.01, 0.02)).norm() < 1e-15);
        QVERIFY((hit->normalInward - Eigen::Vector3d(-1, 0, 0)).norm() < 1e-15);
        QVERIFY(std::abs(hit->distance - 0.07) < 1e-15);
        const auto& m = picker.bulletMesh().mesh();
        QVERIFY(m.faceNormal(hit->triangle).isApprox(Eigen::Vector3d::UnitX()));
    }

    void obliqueRay() {
        const RayPicker picker(bulletOf(t::box({0.06, 0.05, 0.10})));
        const Eigen::Vector3d dir = Eigen::Vector3d(-1, 0, -1).normalized();
        const auto hit = picker.pick({0.05, 0.0, 0.10}, dir);  // lands on the top face at x = 0
        QVERIFY(hit);
        QVERIFY((hit->position - Eigen::Vector3d(0, 0, 0.05)).norm() < 1e-15);
        QVERIFY(hit->normalInward.dot(dir) > 0);  // inward normals point along the incoming ray
    }

    void missesReturnNothing() {
        const RayPicker picker(bulletOf(t::box({0.06, 0.05, 0.10})));
        QVERIFY(!picker.pick({0.1, 0.2, 0.0}, {-1, 0, 0}));
        QVERIFY(!picker.pick({0.1, 0.0, 0.0}, {1, 0, 0}));  // pointing away
        QVERIFY_THROWS_EXCEPTION(std::invalid_argument, picker.pick({0, 0, 0}, {0, 0, 0}));
        QVERIFY_THROWS_EXCEPTION(std::invalid_argument, picker.pick({NAN, 0, 0}, {1, 0, 0}));
    }

    void fromInsideHitsTheFarSideWithInwardNormal() {
        const RayPicker picker(bulletOf(t::box({0.06, 0.05, 0.10})));
        const auto hit = picker.pick({0, 0, 0}, {0, 0, 1});
        QVERIFY(hit);
        QVERIFY(std::abs(hit->position.z() - 0.05) < 1e-15);
        QVERIFY((hit->normalInward - Eigen::Vector3d(0, 0, -1)).norm() < 1e-15);
    }

    void cavityWallNormalPointsIntoTheMaterial() {
        // A 40 x 30 x 20 mm box with a 20 x 10 x 10 mm cavity wound into the
        // cavity. A finger inside the cavity pressing on its wall pushes into
        // the material: from the cavity's centre towards +x the wall is at
        // x = 0.01 and the inward normal is +x (flat and smooth).
        const t::Soup s = t::hollowBox({0.04, 0.03, 0.02}, {0.02, 0.01, 0.01});
        const RayPicker picker(bulletOf(s));
        for (auto mode : {NormalMode::Flat, NormalMode::Smooth}) {
            const auto hit = picker.pick({0, 0.001, 0.002}, {1, 0, 0}, mode);
            QVERIFY(hit);
            QVERIFY(std::abs(hit->position.x() - 0.01) < 1e-15);
            QVERIFY(hit->normalInward.x() >
                    0.5);  // smooth: the cavity's corner normals lean, but stay +x
            if (mode == NormalMode::Flat)
                QVERIFY((hit->normalInward - Eigen::Vector3d::UnitX()).norm() < 1e-15);
        }
        // From outside, the outer face still has its inward normal.
        const auto outer = picker.pick({0.1, 0.001, 0.002}, {-1, 0, 0});
        QVERIFY(outer);
        QVERIFY(std::abs(outer->position.x() - 0.02) < 1e-15);
        QVERIFY((outer->normalInward - Eigen::Vector3d(-1, 0, 0)).norm() < 1e-15);
    }

    void sphereSmoothNormalPointsToTheCentre() {
        const RayPicker picker(bulletOf(t::uvSphere(0.04, 48, 24)));
        const Eigen::Vector3d origin(0.1, 0.03, 0.02);
        const auto aim = (Eigen::Vector3d(0.012, 0.0, 0.0) - origin).normalized();
        const auto flat = picker.pick(origin, aim, NormalMode::Flat);
        const auto smooth = picker.pick(origin, aim, NormalMode::Smooth);
        QVERIFY(flat && smooth);
        const Eigen::Vector3d toCentre = -flat->position.normalized();
        // A face of the 48x24 sphere spans 7.5 degrees: its normal is within
        // that of the radial direction; the interpolated normal much closer.
        const double flatDeg =
            std::acos(std::min(1.0, flat->normalInward.dot(toCentre))) * 180 / std::numbers::pi;
        const double smoothDeg =
            std::acos(std::min(1.0, smooth->normalInward.dot(toCentre))) * 180 / std::numbers::pi;
        QVERIFY2(flatDeg < 7.5, QByteArray::number(flatDeg));
        QVERIFY2(smoothDeg < 1.0, QByteArray::number(smoothDeg));
        QVERIFY(std::abs(flat->position.norm() - 0.04) <
                0.04 * (1 - std::cos(7.5 * std::numbers::pi / 180)));
    }

    // Smooth normals keep the creases the view shades: a click on a box face
    // gives that face's normal. Blending the box's diagonal corner normals
    // gave (-0.40, -0.57, -0.72) for the top face, 44 degrees off. On a can,
    // the side stays smooth and its flat caps stay flat.
    void smoothNormalsKeepCreases() {
        const RayPicker box(bulletOf(t::box({0.06, 0.05, 0.10})));
        for (const Eigen::Vector3d& at :
             {Eigen::Vector3d(0.01, 0.01, 0.2), Eigen::Vector3d(-0.02, 0.015, 0.2),
              Eigen::Vector3d(0.029, -0.024, 0.2)}) {
            const auto hit = box.pick(at, {0, 0, -1}, NormalMode::Smooth);
            QVERIFY(hit);
            QVERIFY2((hit->normalInward - Eigen::Vector3d(0, 0, -1)).norm() < 1e-15,
                     qPrintable(QString("%1 %2 %3")
                                    .arg(hit->normalInward.x())
                                    .arg(hit->normalInward.y())
                                    .arg(hit->normalInward.z())));
        }
        const RayPicker can(bulletOf(t::cylinder(0.035, 0.12, 64)));
        const auto top = can.pick({0.01, 0.02, 0.3}, {0, 0, -1}, NormalMode::Smooth);
        QVERIFY(top);
        QVERIFY((top->normalInward - Eigen::Vector3d(0, 0, -1)).norm() < 1e-15);
        // On the side, a fifth of a 5.6-degree facet from a vertex: the flat
        // normal is 1.7 degrees off the radial direction there, the smooth
        // one much closer (the vertex normals lean a little to the caps).
        const double at = 0.2 * 2 * std::numbers::pi / 64;
        const Eigen::Vector3d radial(std::cos(at), std::sin(at), 0);
        const Eigen::Vector3d from = 0.2 * radial + Eigen::Vector3d(0, 0, 0.06);
        const auto side = can.pick(from, -radial, NormalMode::Smooth),
                   flat = can.pick(from, -radial);
        QVERIFY(side && flat);
        const auto degreesOff = [&](const Eigen::Vector3d& n) {
            return std::acos(std::min(1.0, -n.dot(radial))) * 180 / std::numbers::pi;
        };
        QVERIFY2(degreesOff(flat->normalInward) > 1.6,
                 QByteArray::number(degreesOff(flat->normalInward)));
        QVERIFY2(degreesOff(side->normalInward) < 0.05,
                 QByteArray::number(degreesOff(side->normalInward)));
    }

    void autoPlacementIsAFeasibleGrasp() {
        const auto mesh = bulletOf(t::cylinder(0.035, 0.12, 64));
        const RayPicker picker(mesh);
        const MassProperties props = computeMassProperties(mesh->mesh());
        const auto contacts =
            autoPlaceContacts(picker, props.centerOfMass, Eigen::Vector3d::UnitZ(), 0.1);
        for (int k = 0; k < 3; ++k) {
            QVERIFY(std::abs(contacts[k].position.z() - 0.06) < 1e-12);
            QVERIFY(std::abs(contacts[k].normalInward.z()) < 1e-12);
            QVERIFY(contacts[k].normalInward.dot(contacts[k].position - props.centerOfMass) < 0);
            const double angle = std::atan2(contacts[k].position.y(), contacts[k].position.x());
            const double want =
                std::remainder(0.1 + 2 * std::numbers::pi * k / 3, 2 * std::numbers::pi);
            QVERIFY(std::abs(std::remainder(angle - want, 2 * std::numbers::pi)) < 1e-9);
        }
        trigrasp::grasp::GraspSpec spec;
        spec.contacts = contacts;
        spec.friction = {0.8, 0.9};
        const trigrasp::grasp::GraspTracker tracker(spec);
        QVERIFY2(tracker.initial().feasible, tracker.initial().reason.english().c_str());
    }
};

QTEST_APPLESS_MAIN(TestPicking)
#include "tst_picking.moc"
