// trigrasp-cli hand on the bundled hand: the JSON contract (joints in URDF
// order, fingers with their Jacobians, torques J^T f), --base, --reach on the
// default scene, a bare URDF with --tips, and bad input refused with exit 2
// and one line on standard error naming what was wrong.
#include <Eigen/Geometry>
#include <QJsonArray>
#include <QJsonDocument>
#include <QJsonObject>
#include <QProcess>
#include <QtTest>
#include <cmath>

#include "../support/CliRun.h"

namespace {

const QString kHand = QStringLiteral(TRIGRASP_SOURCE_DIR "/assets/hands/trihand.hand.json");
const QString kUrdf = QStringLiteral(TRIGRASP_SOURCE_DIR "/assets/hands/trihand.urdf");
const QString kScene = QStringLiteral(TRIGRASP_SOURCE_DIR "/assets/scenes/default.trigrasp.json");

using Run = trigrasp::test::CliOutput;

Run hand(const QStringList& args) {
    return trigrasp::test::runCliBytes(QStringList{"hand"} + args);
}

Eigen::Vector3d vec(const QJsonValue& v) {
    const QJsonArray a = v.toArray();
    return {a[0].toDouble(), a[1].toDouble(), a[2].toDouble()};
}

/// tau = J^T f from the output's own Jacobians and forces, per joint name.
void checkTorques(const QJsonObject& o) {
    QMap<QString, double> expected;
    const QJsonArray fingers = o["fingers"].toArray();
    for (int i = 0; i < 3; ++i) {
        const QJsonObject f = fingers[i].toObject();
        const Eigen::Vector3d force = vec(o["forces"].toArray()[i]);
        const QJsonArray rows = f["jacobian"].toArray();
        const QJsonArray names = f["joints"].toArray();
        QCOMPARE(rows.size(), 3);
        for (int c = 0; c < names.size(); ++c) {
            double t = 0;
            for (int r = 0; r < 3; ++r) t += rows[r].toArray()[c].toDouble() * force[r];
            expected[names[c].toString()] += t;
        }
    }
    const QJsonArray joints = o["joints"].toArray();
    QCOMPARE(o["torques"].toArray().size(), joints.size());
    for (int j = 0; j < joints.size(); ++j) {
        const QJsonObject joint = joints[j].toObject();
        const double want = expected.value(joint["name"].toString(), 0.0);
        QVERIFY2(std::abs(joint["torque"].toDouble() - want) <= 1e-12 * (1 + std::abs(want)),
                 qPrintable(joint["name"].toString()));
        QCOMPARE(o["torques"].toArray()[j].toDouble(), joint["torque"].toDouble());
    }
}

void expectRefused(const QStringList& args, const QString& part) {
    const Run r = hand(args);
    QCOMPARE(r.code, 2);
    QVERIFY(r.out.isEmpty());
    const QString first = QString::fromUtf8(r.err).split('\n').first();
    QVERIFY2(first.startsWith("trigrasp-cli hand: ") && first.contains(part),
             qPrintable(QString::fromUtf8(r.err)));
}

}  // namespace

class TestHandCli : public QObject {
    Q_OBJECT
private slots:
    void forwardKinematicsContract() {
        const Run r =
            hand({kHand, "--q", "f1_pitch1=0.3,f2_yaw=-0.2", "--forces", "0,0,-1;1,0,0;0,2,0.5"});
        QCOMPARE(r.code, 0);
        const QJsonObject o = r.json();
        const QJsonArray joints = o["joints"].toArray();
        QCOMPARE(
            joints.size(),
            12);  // per finger yaw, pitch1, pitch2, the fixed tip joint, as the URDF lists them
        const QStringList kinds{"_yaw", "_pitch1", "_pitch2", "_tip_joint"};
        for (int j = 0; j < 12; ++j) {
            const QJsonObject joint = joints[j].toObject();
            QCOMPARE(joint["name"].toString(), QString("f%1%2").arg(j / 4 + 1).arg(kinds[j % 4]));
            const bool fixed = j % 4 == 3;
            QCOMPARE(joint["type"].toString(), fixed ? QString("fixed") : QString("revolute"));
            for (const char* key : {"finger", "q", "lower", "upper", "effort_limit", "torque"})
                QVERIFY2(joint.contains(key), key);
            QCOMPARE(joint["finger"].toInt(), j / 4 + 1);
            if (!fixed) {
                QVERIFY(joint["lower"].toDouble() < joint["upper"].toDouble());
                QVERIFY(joint["effort_limit"].toDouble() >
                        0);  // from the hand file's torque_limits
            }
        }
        QCOMPARE(joints[1].toObject()["q"].toDouble(), 0.3);
        QCOMPARE(joints[4].toObject()["q"].toDouble(), -0.2);
        QCOMPARE(joints[2].toObject()["q"].toDouble(), 0.0);
        const QJsonArray fingers = o["fingers"].toArray();
        QCOMPARE(fingers.size(), 3);
        for (int i = 0; i < 3; ++i) {
            const QJsonObject f = fingers[i].toObject();
            QCOMPARE(f["tip_link"].toString(), QString("f%1_tip").arg(i + 1));
            QCOMPARE(f["joints"].toArray().size(), 3);
            for (const QJsonValue& row : f["jacobian"].toArray()) QCOMPARE(row.toArray().size(), 3);
        }
        // finger 3 straight: its tip centre is 5.5 cm out along -240 degrees, 1.2 + 6.5 + 6 cm
        // along z
        const Eigen::Vector3d tip3 = vec(fingers[2].toObject()["tip_centre"]);
        const Eigen::Vector3d expected(0.055 * std::cos(-4 * M_PI / 3),
                                       0.055 * std::sin(-4 * M_PI / 3), 0.137);
        QVERIFY((tip3 - expected).norm() <
                1e-10);  // the URDF writes 9 significant digits: 0.0476313972
        checkTorques(o);
        QVERIFY(std::abs(joints[1].toObject()["torque"].toDouble()) > 0.01);
        QVERIFY(o["torque_sign"].toString().contains("on the object"));
    }

    void basePoseMovesEverything() {
        const QJsonObject at0 = hand({kHand, "--q", "f1_pitch2=0.5"}).json();
        const Run moved =
            hand({kHand, "--q", "f1_pitch2=0.5", "--base", "0.1,-0.2,0.3,0.4,-0.5,0.6"});
        QCOMPARE(moved.code, 0);
        const Eigen::Matrix3d r = (Eigen::AngleAxisd(0.6, Eigen::Vector3d::UnitZ()) *
                                   Eigen::AngleAxisd(-0.5, Eigen::Vector3d::UnitY()) *
                                   Eigen::AngleAxisd(0.4, Eigen::Vector3d::UnitX()))
                                      .toRotationMatrix();
        for (int i = 0; i < 3; ++i) {
            const Eigen::Vector3d a = vec(at0["fingers"].toArray()[i].toObject()["tip_centre"]);
            const Eigen::Vector3d b =
                vec(moved.json()["fingers"].toArray()[i].toObject()["tip_centre"]);
            QVERIFY((b - (r * a + Eigen::Vector3d(0.1, -0.2, 0.3))).norm() < 1e-12);
        }
    }

    void reachesTheDefaultScene() {
        const Run r = hand({kHand, "--reach", kScene});
        QCOMPARE(r.code, 0);
        const QJsonObject o = r.json();
        double forceSum = 0;
        for (int i = 0; i < 3; ++i) {
            const QJsonObject f = o["fingers"].toArray()[i].toObject();
            QVERIFY(f["reached"].toBool());
            QVERIFY(f["distance"].toDouble() <= 1e-9);
            QVERIFY((vec(f["tip_centre"]) - vec(f["target"])).norm() <= 1e-9);
            // the tip sphere touches the contact: its centre is one radius from it
            QVERIFY(std::abs((vec(f["target"]) - vec(f["contact"])).norm() - 0.008) < 1e-12);
            forceSum += vec(o["forces"].toArray()[i]).z();
        }
        // the final forces carry the 0.4 kg can
        QVERIFY(std::abs(forceSum - 0.4 * 9.81) < 1e-6);
        for (const QJsonValue& j : o["joints"].toArray()) {
            const QJsonObject joint = j.toObject();
            if (joint["type"].toString() == "fixed") continue;
            QVERIFY(joint["q"].toDouble() >= joint["lower"].toDouble());
            QVERIFY(joint["q"].toDouble() <= joint["upper"].toDouble());
        }
        checkTorques(o);
    }

    void bareUrdfWithTips() {
        const Run r = hand({kUrdf, "--tips", "f1_tip,f2_tip,f3_distal"});
        QCOMPARE(r.code, 0);
        const QJsonObject f3 = r.json()["fingers"].toArray()[2].toObject();
        QCOMPARE(f3["radius"].toDouble(), 0.0);
        QCOMPARE(f3["joints"].toArray().size(), 3);
        QVERIFY(std::abs(vec(f3["tip_centre"]).z() - 0.077) < 1e-12);  // the distal link's origin
        QVERIFY(r.json()["joints"].toArray()[0].toObject()["effort_limit"].isNull());  // the URDF
                                                                                       // has none
    }

    void badInputIsRefused() {
        expectRefused({}, "expected a hand file");
        expectRefused({kUrdf}, "--tips");
        expectRefused({kHand, "--tips", "a,b,c"}, "--tips");
        expectRefused({kUrdf, "--tips", "f1_tip,f2_tip"}, "three link names");
        expectRefused({kUrdf, "--tips", "f1_tip,f2_tip,nail"}, "'nail'");
        expectRefused({kHand, "--q", "wrist=1"}, "no joint 'wrist'");
        expectRefused({kHand, "--q", "f1_tip_joint=1"}, "fixed");
        expectRefused({kHand, "--q", "f1_yaw=x"}, "f1_yaw");
        expectRefused({kHand, "--forces", "1,2,3;4,5,6"}, "three forces");
        expectRefused({kHand, "--forces", "1,2;4,5,6;7,8,9"}, "3 comma-separated");
        expectRefused({kHand, "--base", "0,0,0"}, "--base");
        expectRefused({kHand, "--frobnicate"}, "unknown option");
        expectRefused({kHand, "--q", "f1_yaw=0", "--q", "f1_yaw=1"}, "given twice");
        expectRefused({kHand, "--reach", kScene, "--forces", "0,0,0;0,0,0;0,0,0"}, "--forces");
        expectRefused({QStringLiteral(TRIGRASP_BINARY_DIR "/no/such.hand.json")}, "cannot open");
        expectRefused(
            {kHand, "--reach", QStringLiteral(TRIGRASP_BINARY_DIR "/no/such.trigrasp.json")},
            "such.trigrasp.json");
    }
};

QTEST_GUILESS_MAIN(TestHandCli)
#include "tst_hand_cli.moc"
