// trigrasp-cli quality and synthesize: every key the issue names, numbers
// that the reference implementation reproduces from the JSON alone (the
// contacts, mu, the edges, the characteristic length and each first edge
// tangent), errors on standard error with exit 2, and a written scene whose
// quality is the best grasp's.
#include <QDir>
#include <QJsonArray>
#include <QJsonDocument>
#include <QJsonObject>
#include <QProcess>
#include <QTemporaryDir>
#include <QtTest>

#include "../support/CliRun.h"
#include "ReferenceHull.h"
#include "TestMeshes.h"

using namespace trigrasp::quality;

namespace {

using Run = trigrasp::test::CliRun;

Run cli(const QStringList& args) { return trigrasp::test::runCli(args, 300000); }

Eigen::Vector3d vec(const QJsonValue& v) {
    const QJsonArray a = v.toArray();
    return {a[0].toDouble(), a[1].toDouble(), a[2].toDouble()};
}

bool agree(double a, double b) { return std::abs(a - b) <= 1e-6 * std::max(std::abs(b), 1e-12); }

// The reference's numbers from one grasp's JSON; the centre of mass is the
// one thing the JSON does not state, so the caller gives it.
void checkAgainstReference(const QJsonObject& j, const Eigen::Vector3d& com) {
    reference::RefGrasp r;
    const QJsonArray contacts = j["contacts"].toArray();
    QCOMPARE(contacts.size(), 3);
    for (int i = 0; i < 3; ++i) {
        const QJsonObject c = contacts[i].toObject();
        r.p[i] = vec(c["position"]);
        r.n[i] = vec(c["normal"]).normalized();
        r.t1[i] = vec(c["first_edge_tangent"]);
        QVERIFY(std::abs(r.t1[i].norm() - 1) < 1e-12);
        QVERIFY(std::abs(r.t1[i].dot(r.n[i])) < 1e-12);
    }
    r.c = com;
    r.mu = j["mu"].toDouble();
    r.m = j["edges"].toInt();
    r.length = j["characteristic_length"].toDouble();
    const double inside = reference::insideDistanceL1(r);
    const bool closure = inside > 1e-9;
    QCOMPARE(j["force_closure"].toBool(), closure);
    QVERIFY(agree(j["epsilon_l1"].toDouble(), closure ? inside : 0.0));
    const double linf = reference::insideDistanceLinf(r);
    QVERIFY(agree(j["epsilon_linf"].toDouble(), linf > 1e-9 ? linf : 0.0));
    std::vector<reference::VecX> pts;
    for (const auto& w : reference::edgeWrenches(r)) pts.emplace_back(w);
    QVERIFY(agree(j["gws_volume"].toDouble(), reference::hullVolume(pts)));
    double iso = 0;
    QVERIFY(agree(j["sigma_min"].toDouble(), reference::sigmaMin(r, &iso)));
    QVERIFY(agree(j["isotropy"].toDouble(), iso));
}

}  // namespace

class TestQualityCli : public QObject {
    Q_OBJECT
    QTemporaryDir dir_{QString(TRIGRASP_BINARY_DIR) + "/tst_quality_cli-XXXXXX"};

private slots:
    void qualityOfABundledScene() {
        const QString scene = QString(TRIGRASP_SOURCE_DIR) + "/assets/scenes/box.trigrasp.json";
        const Run r = cli({"quality", scene});
        QVERIFY2(r.code == 0, qPrintable(r.err));
        for (const char* key :
             {"epsilon_l1", "epsilon_linf", "gws_volume", "sigma_min", "isotropy", "force_closure",
              "characteristic_length", "mu", "edges", "k_star_per_weight", "max_force_per_weight",
              "holding_margin", "contacts"})
            QVERIFY2(r.json.contains(key), key);
        QCOMPARE(r.json["edges"].toInt(), 8);
        QCOMPARE(r.json["mu"].toDouble(), 0.8);  // the box scene's mu0
        // The box mesh is 60 x 50 x 100 mm about its centre (0, 0, 0.05): its
        // centre of mass; the largest distance to a vertex is the half diagonal.
        const Eigen::Vector3d com(0, 0, 0.05);
        QVERIFY(std::abs(r.json["characteristic_length"].toDouble() -
                         0.5 * std::sqrt(0.06 * 0.06 + 0.05 * 0.05 + 0.1 * 0.1)) < 1e-9);
        checkAgainstReference(r.json, com);
        const Run m16 = cli({"quality", scene, "--edges", "16"});
        QCOMPARE(m16.json["edges"].toInt(), 16);
        QVERIFY(m16.json["epsilon_l1"].toDouble() >= r.json["epsilon_l1"].toDouble());
    }

    void robustIsSeeded() {
        const QString scene = QString(TRIGRASP_SOURCE_DIR) + "/assets/scenes/box.trigrasp.json";
        const QStringList args{"quality", scene,    "--robust", "30",     "--dmu",
                               "0.1",     "--dpos", "0.002",    "--seed", "4"};
        const Run a = cli(args), b = cli(args);
        QVERIFY2(a.code == 0, qPrintable(a.err));
        const QJsonObject ra = a.json["robust"].toObject();
        QCOMPARE(ra["samples"].toInt(), 30);
        QCOMPARE(ra, b.json["robust"].toObject());
        const double p = ra["force_closure_probability"].toDouble();
        QVERIFY(p >= 0.0 && p <= 1.0);
        QVERIFY(ra["quantile_05"].toDouble() <= ra["mean"].toDouble());
    }

    void badInputExitsTwo() {
        const QString scene = QString(TRIGRASP_SOURCE_DIR) + "/assets/scenes/box.trigrasp.json";
        const QList<QStringList> bad{
            {"quality"},
            {"quality", scene, "--edges", "3"},
            {"quality", scene, "--edges", "65"},
            {"quality", scene, "--measure", "nonsense"},
            {"quality", scene, "--dmu", "0.1"},
            {"quality", scene, "--robust", "10", "--dmu", "0.8"},  // not below mu0
            {"quality", dir_.filePath("missing.trigrasp.json")},
            {"synthesize"},
            {"synthesize", "--mesh", "a.stl", "--scene", scene},
            {"synthesize", "--scene", scene, "--samples", "2"},
            {"synthesize", "--scene", scene, "--top", "0"},
        };
        for (const QStringList& args : bad) {
            const Run r = cli(args);
            QVERIFY2(r.code == 2, qPrintable(args.join(' ')));
            QVERIFY2(r.err.startsWith("trigrasp-cli "), qPrintable(r.err));
            QVERIFY(r.json.isEmpty());
        }
    }

    // Synthesis on a box mesh; the written scene's quality is the best grasp's.
    void synthesizeWritesTheBest() {
        const std::string mesh = trigrasp::scene::test::write(
            trigrasp::scene::test::box({0.06, 0.05, 0.1}), trigrasp::scene::test::Format::StlBinary,
            dir_.path().toStdString(), "box");
        const QString out = dir_.filePath("best.trigrasp.json");
        const Run r =
            cli({"synthesize", "--mesh", QString::fromStdString(mesh), "--units", "m", "--samples",
                 "60", "--top", "3", "--seed", "2", "--threads", "2", "--write-scene", out});
        QVERIFY2(r.code == 0, qPrintable(r.err));
        const QJsonArray grasps = r.json["grasps"].toArray();
        QVERIFY(!grasps.isEmpty() && grasps.size() <= 3);
        const QJsonObject best = grasps[0].toObject();
        QVERIFY(best["force_closure"].toBool());
        checkAgainstReference(best, Eigen::Vector3d::Zero());
        const Run q = cli({"quality", out});
        QVERIFY2(q.code == 0, qPrintable(q.err));
        QVERIFY(agree(q.json["epsilon_l1"].toDouble(), best["epsilon_l1"].toDouble()));
        // The same seed, the same grasps.
        const Run again = cli({"synthesize", "--mesh", QString::fromStdString(mesh), "--units", "m",
                               "--samples", "60", "--top", "3", "--seed", "2", "--threads", "1"});
        QCOMPARE(again.json["grasps"].toArray()[0].toObject()["epsilon_l1"].toDouble(),
                 best["epsilon_l1"].toDouble());
    }
};

QTEST_GUILESS_MAIN(TestQualityCli)
#include "tst_quality_cli.moc"
