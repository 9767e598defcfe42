// The scene's hand in the open document: the default scene loads its hand
// and every tip centre reaches contact - radius * inward normal; the torques
// are J^T ff, checked against central differences of the tip centres; a
// drag keeps the fingers on their contacts frame after frame, and the
// per-frame hand path allocates nothing; a finger out of reach, a joint over
// its limit and a link in the object are shown in the view, the legend and
// the banner; the hand's base moves with the hand following.
#include <QtTest>

#include "../support/AllocationCounter.h"
#include "document/GraspDocument.h"
#include "document/HandTrack.h"
#include "scene/BulletMesh.h"
#include "scene/SceneIO.h"
#include "viewport/Palette.h"

using namespace trigrasp;
using widgets::GraspDocument;

namespace {

const QString kDefault = QStringLiteral(TRIGRASP_SOURCE_DIR "/assets/scenes/default.trigrasp.json");

/// The tip centre finger I should be at: its contact minus radius times the
/// inward normal, as the object stands.
Eigen::Vector3d target(const GraspDocument& doc, int i) {
    const grasp::Contact& c = doc.scene().contacts[i];
    const double r = doc.hand()->model().finger(i).radius;
    return doc.worldFromObject() * c.position -
           r * (doc.worldFromObject().linear() * c.normalInward);
}

bool legendSays(const GraspDocument& doc, const QString& part) {
    for (const auto& line : widgets::OverlayText::of(doc).legend)
        if (line.text.contains(part)) return true;
    return false;
}

}  // namespace

class TestHandDocument : public QObject {
    Q_OBJECT

private slots:
    void defaultSceneHoldsTheCanWithItsHand() {
        GraspDocument doc;
        QString error;
        QVERIFY2(doc.loadScene(kDefault, &error), qPrintable(error));
        QVERIFY2(doc.hand(), qPrintable(doc.handProblem()));
        QCOMPARE(doc.hand()->model().dof(), 9);
        for (int i = 0; i < 3; ++i) {
            QVERIFY(doc.hand()->fingerReached(i));
            // IK's reach tolerance is 1e-9 m.
            QVERIFY((doc.hand()->frame().fingers[i].tipCentre - target(doc, i)).norm() <= 1e-9);
        }
        const widgets::HandView& v = doc.viewState().hand;
        QVERIFY(v.shown);
        QCOMPARE(v.partCount, int(doc.hand()->model().visuals().size()));
        for (int i = 0; i < 3; ++i) QVERIFY(v.fingers[i].reached);
        QVERIFY(doc.collisions().empty());
        QVERIFY(!legendSays(doc, QStringLiteral("out of reach")));
    }

    void torquesAreTheJacobianTransposeOfTheFinalForces() {
        GraspDocument doc;
        QVERIFY(doc.loadScene(kDefault, nullptr));
        const widgets::HandTrack& h = *doc.hand();
        const hand::HandModel& m = h.model();
        hand::JointVector q = h.frame().q;
        // Central differences with a step of 1e-6 rad: truncation ~ h^2 * 0.2 m
        // = 2e-13 m, rounding ~ 1e-16 * 0.2 m / 1e-6 = 2e-11 m per radian;
        // times the final forces (< 20 N) well under 1e-8 N·m.
        const double step = 1e-6;
        double largest = 0;
        for (int k = 0; k < m.dof(); ++k) {
            double tau = 0;
            for (int i = 0; i < 3; ++i) {
                hand::JointVector a = q, b = q;
                a[k] += step;
                b[k] -= step;
                const Eigen::Vector3d d =
                    (m.tipCentre(i, a, h.worldFromHand()) - m.tipCentre(i, b, h.worldFromHand())) /
                    (2 * step);
                tau += d.dot(doc.solution().finalForce[i]);
            }
            QVERIFY2(
                std::abs(tau - h.frame().torque[k]) < 1e-8,
                qPrintable(
                    QStringLiteral("joint %1: %2 vs %3").arg(k).arg(tau).arg(h.frame().torque[k])));
            largest = std::max(largest, std::abs(tau));
        }
        QVERIFY(largest > 0.01);  // the forces hold a 0.4 kg can: torques are not all zero
    }

    void fingersFollowADrag() {
        GraspDocument doc;
        QVERIFY(doc.loadScene(kDefault, nullptr));
        // 20 frames, 10 mm and 3 degrees in all: the fingers' reach around
        // the default grasp is a few centimetres.
        for (int f = 0; f < 20; ++f) {
            doc.translate(Eigen::Vector3d(0.0004, -0.0003, 0.0002));
            doc.rotateAboutCentre(Eigen::Vector3d(0.2, 0.1, 1), 0.0025);
            for (int i = 0; i < 3; ++i) {
                QVERIFY2(doc.hand()->fingerReached(i), qPrintable(QString::number(f)));
                QVERIFY((doc.hand()->frame().fingers[i].tipCentre - target(doc, i)).norm() <= 1e-9);
                const QVector3D drawn = doc.viewState().hand.fingers[i].tip;
                const Eigen::Vector3d tip = doc.hand()->frame().fingers[i].tipCentre;
                QVERIFY(std::abs(drawn.x() - tip.x()) < 1e-6f);
            }
        }
    }

    void perFrameHandPathAllocatesNothing() {
        const scene::Scene s = scene::loadScene(kDefault.toStdString());
        const auto mesh = scene::loadSceneMesh(s, kDefault.toStdString()).mesh;
        widgets::HandTrack h(scene::resolveHandPath(s, kDefault.toStdString()));
        h.setWorld(std::make_shared<scene::BulletMesh>(mesh), s.environment);
        grasp::ForceSolution solution;
        for (int i = 0; i < 3; ++i) solution.finalForce[i] = Eigen::Vector3d(1, -2, 0.5);
        widgets::HandView view;
        Eigen::Isometry3d pose = s.object.worldFromObject;
        h.follow(s, s.hand->worldFromHand, pose, &solution);  // from the neutral pose
        h.fillView(view);
        const long before = test::allocations.load();
        for (int f = 0; f < 100; ++f) {
            pose.pretranslate(Eigen::Vector3d(2e-5, 4e-5, -2e-5));
            h.follow(s, s.hand->worldFromHand, pose, &solution);
            h.fillView(view);
        }
        QCOMPARE(test::allocations.load() - before, 0L);
        for (int i = 0; i < 3; ++i) QVERIFY(h.fingerReached(i));
    }

    void fingerOutOfReachIsRedWithItsDistance() {
        GraspDocument doc;
        QVERIFY(doc.loadScene(kDefault, nullptr));
        // The can 10 cm aside: no finger can follow it whole.
        doc.translate(Eigen::Vector3d(0.10, 0, 0));
        const widgets::HandTrack& h = *doc.hand();
        int out = 0;
        for (int i = 0; i < 3; ++i) {
            if (h.fingerReached(i)) continue;
            ++out;
            const double d = h.frame().fingers[i].distance;
            QVERIFY(d > 1e-3);
            // The distance is the tip's from its target.
            QVERIFY(std::abs((h.frame().fingers[i].tipCentre - target(doc, i)).norm() - d) < 1e-9);
            QVERIFY(!doc.viewState().hand.fingers[i].reached);
        }
        QVERIFY(out > 0);
        bool red = false;
        const widgets::HandView& v = doc.viewState().hand;
        for (int p = 0; p < v.partCount; ++p)
            red = red || (v.parts[p].finger >= 0 && !h.fingerReached(v.parts[p].finger) &&
                          v.parts[p].color == widgets::palette::kOutOfReach.view.rgba());
        QVERIFY(red);
        QVERIFY(legendSays(doc, QStringLiteral("out of reach")));
    }

    void jointOverItsLimitIsSaid() {
        GraspDocument doc;
        QVERIFY(doc.loadScene(kDefault, nullptr));
        scene::Scene s = doc.scene();
        s.object.massKg =
            8.0;  // twenty times the can: 0.19 N·m at pitch1 becomes 3.9, over its 2.5
        for (auto& f : s.fingers) f.maxForceNewton.reset();
        doc.setScene(s);
        QVERIFY(doc.solution().feasible);
        const widgets::HandTrack& h = *doc.hand();
        int over = 0;
        for (int q = 0; q < h.model().dof(); ++q) {
            const double ratio =
                std::abs(h.frame().torque[q]) / *h.model().movingJoint(q).effortLimit;
            QCOMPARE(h.overLimit(q), ratio > 1);
            QCOMPARE(doc.viewState().hand.joints[q].overLimit, ratio > 1);
            over += h.overLimit(q);
        }
        QVERIFY(over > 0);
        QVERIFY(legendSays(doc, QStringLiteral("over its torque limit")));
    }

    void linkInTheObjectIsACollision() {
        GraspDocument doc;
        QVERIFY(doc.loadScene(kDefault, nullptr));
        // The palm 12 cm lower: into the top of the can.
        doc.translateHand(Eigen::Vector3d(0, 0, -0.12));
        bool link = false;
        for (const scene::CollisionPair& p : doc.collisions()) {
            QVERIFY(p.a.kind != scene::BodyKind::Finger && p.b.kind != scene::BodyKind::Finger);
            link = link ||
                   (p.a.kind == scene::BodyKind::HandLink && p.b.kind == scene::BodyKind::Object);
        }
        QVERIFY(link);
        QVERIFY(doc.viewState().objectColliding);
        QVERIFY(!doc.graspOk());
        QVERIFY2(doc.bannerText().contains(QStringLiteral("The hand's link")),
                 qPrintable(doc.bannerText()));
        // Back up: clear again, every finger on its contact.
        doc.translateHand(Eigen::Vector3d(0, 0, 0.12));
        QVERIFY(doc.collisions().empty());
        for (int i = 0; i < 3; ++i) QVERIFY(doc.hand()->fingerReached(i));
    }

    void hiddenHandLeavesTheLegend() {
        GraspDocument doc;
        QVERIFY(doc.loadScene(kDefault, nullptr));
        doc.translate(Eigen::Vector3d(0.10, 0, 0));
        QVERIFY(legendSays(doc, QStringLiteral("out of reach")));
        widgets::ViewOptions o = doc.viewState().options;
        o.hand = false;
        doc.setViewOptions(o);
        QVERIFY(!legendSays(doc, QStringLiteral("out of reach")));
    }

    void sceneWithoutHandAndBadHandFile() {
        scene::Scene s = scene::loadScene(kDefault.toStdString());
        GraspDocument doc;
        QVERIFY(doc.loadScene(kDefault, nullptr));
        s.hand->filePath = "no-such.hand.json";
        doc.setScene(s);
        QVERIFY(!doc.hand());
        QVERIFY2(doc.handProblem().contains(QStringLiteral("no-such.hand.json")),
                 qPrintable(doc.handProblem()));
        QVERIFY(!doc.viewState().hand.shown);
        s.hand.reset();
        doc.setScene(s);
        QVERIFY(!doc.hand());
        QVERIFY(doc.handProblem().isEmpty());
    }
};

QTEST_MAIN(TestHandDocument)
#include "tst_hand_document.moc"
