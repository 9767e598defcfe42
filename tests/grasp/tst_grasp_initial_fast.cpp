// The fast initial grasp (exact enumeration for eqs 8-11, optimality
// conditions or a barrier method for the max-margin problem) against the
// NLopt SLSQP reference it replaced, on the problem files and on 10^5 random
// grasps: the same feasibility everywhere, never a higher eq 8, and the same
// lambda to 1e-9 relative wherever SLSQP reached the minimum. Eq 8 is not
// convex: SLSQP from five starts can end in a local minimum of a side with
// a higher objective (then the fast lambda is a different, better one), and
// on a side where eq 8 is flat it stops round-off limited a few 1e-9 away
// (eq 8 equal to 1e-16 there); both are counted and reported.
#include <QDir>
#include <QFile>
#include <QJsonArray>
#include <QJsonDocument>
#include <QJsonObject>
#include <QtTest>

#include "GraspTestUtil.h"
#include "grasp/GraspModel.h"
#include "grasp/InitialGraspSolver.h"

using namespace trigrasp::grasp;
using namespace trigrasp::grasp::test;

namespace {

Vec3 vec(const QJsonValue& v) {
    const QJsonArray a = v.toArray();
    return Vec3(a[0].toDouble(), a[1].toDouble(), a[2].toDouble());
}

// Contacts anywhere in a cube, normals towards the centroid tilted by up to
// about 40 degrees, friction 0.3..2: grasps whose best forces are unequal, on
// a side or a corner of the cones' polygon as often as inside it.
GraspSpec wideGrasp(std::mt19937& g) {
    std::uniform_real_distribution<double> u(-1, 1), mu(0.3, 2.0), sf(0.5, 0.99), tilt(0, 1);
    GraspSpec s;
    s.friction.mu0 = mu(g);
    s.friction.safetyFactor = sf(g);
    const double r = std::pow(10.0, 3 * u(g));
    const Vec3 centre = 4 * r * Vec3(u(g), u(g), u(g));
    for (auto& c : s.contacts) c.position = centre + r * Vec3(u(g), u(g), u(g));
    const Vec3 mid = (s.contacts[0].position + s.contacts[1].position + s.contacts[2].position) / 3;
    const double t = tilt(g);
    for (auto& c : s.contacts)
        c.normalInward = (mid - c.position).normalized() + t * Vec3(u(g), u(g), u(g));
    return s;
}

struct Agreement {
    int compared = 0, feasible = 0, differ = 0, nloptHigher = 0, nloptFlat = 0;
    double worst = 0;
    QString first;
};

void compare(const GraspSpec& s, Agreement& a, const QString& name) {
    Triple n;
    try {
        n = validatedNormals(s);
    } catch (const InputError&) {
        return;  // a thin triangle: no model
    }
    const Triple p = contactPositions(s);
    const InitialGrasp fast = solveInitialGrasp(p, n, s.friction);
    const InitialGrasp ref = solveInitialGraspNlopt(p, n, s.friction);
    ++a.compared;
    if (fast.feasible != ref.feasible) {
        ++a.differ;
        if (a.first.isEmpty())
            a.first =
                name + QStringLiteral(": feasible %1 vs %2").arg(fast.feasible).arg(ref.feasible);
        return;
    }
    if (!fast.feasible) return;
    ++a.feasible;
    const double rel = (fast.lambda - ref.lambda).norm() / ref.lambda.norm();
    a.worst = std::max(a.worst, rel);
    // NLopt's answer meets the constraints to 1e-10 (on |Fg| = 1), so it may
    // lie outside a cone by that much, where eq 8 (gradient O(1)) can be
    // lower by about as much
    constexpr double kNloptSlack = 1e-10;
    if (fast.objective > ref.objective + kNloptSlack) {
        ++a.differ;
        if (a.first.isEmpty())
            a.first = name + QStringLiteral(": fast objective %1 above NLopt's %2")
                                 .arg(fast.objective)
                                 .arg(ref.objective);
        return;
    }
    if (rel <= 1e-9) return;
    if (fast.objective < ref.objective - kNloptSlack) {
        ++a.nloptHigher;
        return;
    }
    if (rel <= 1e-7) {
        ++a.nloptFlat;
        return;
    }
    {
        ++a.differ;
        if (a.first.isEmpty())
            a.first = name +
                      QStringLiteral(": |dlambda|/|lambda| = %1, objective %2 (fast) vs %3 (NLopt)")
                          .arg(rel)
                          .arg(fast.objective)
                          .arg(ref.objective);
    }
}

}  // namespace

class TestInitialFast : public QObject {
    Q_OBJECT
private slots:
    void sameLambdaOnTheProblemFiles() {
        const QDir dir(QStringLiteral(TRIGRASP_SOURCE_DIR "/tests/data/grasp"));
        Agreement a;
        int files = 0;
        for (const QString& f : dir.entryList({QStringLiteral("*.problem.json")})) {
            QFile file(dir.filePath(f));
            QVERIFY(file.open(QIODevice::ReadOnly));
            const QJsonObject o = QJsonDocument::fromJson(file.readAll()).object();
            const QJsonArray contacts = o.value("contacts").toArray();
            if (contacts.size() != 3 || !o.value("friction").isObject())
                continue;  // a bad-input file
            GraspSpec s;
            s.friction.mu0 = o.value("friction").toObject().value("mu0").toDouble();
            s.friction.safetyFactor =
                o.value("friction").toObject().value("safety_factor").toDouble();
            if (!(s.friction.mu0 > 0) ||
                !(s.friction.safetyFactor > 0 && s.friction.safetyFactor < 1))
                continue;
            for (int j = 0; j < 3; ++j) {
                s.contacts[j].position = vec(contacts[j].toObject().value("position"));
                s.contacts[j].normalInward = vec(contacts[j].toObject().value("normal"));
            }
            ++files;
            compare(s, a, f);
        }
        QVERIFY2(files >= 8, qPrintable(QString::number(files)));
        QVERIFY2(a.differ == 0, qPrintable(a.first));
        QCOMPARE(a.nloptHigher + a.nloptFlat, 0);
    }

    void sameLambdaOnRandomGrasps() {
        std::mt19937 g(2026);
        Agreement a;
        for (int i = 0; i < 100000; ++i) {
            const GraspSpec s =
                i % 2 ? wideGrasp(g) : randomGrasp(g, std::pow(10.0, (i % 7) - 3.0));
            compare(s, a, QStringLiteral("grasp %1").arg(i));
        }
        qInfo(
            "%d grasps compared, %d feasible; NLopt in a higher local minimum %d, stopped on a "
            "flat side %d; "
            "largest relative difference %.3g",
            a.compared, a.feasible, a.nloptHigher, a.nloptFlat, a.worst);
        QVERIFY(a.feasible >= 50000);
        // measured: 0.1 % and 0.1 % of the feasible grasps
        QVERIFY(a.nloptHigher + a.nloptFlat <= a.feasible / 100);
        QVERIFY2(a.differ == 0, qPrintable(QStringLiteral("%1 of %2 differ; first %3")
                                               .arg(a.differ)
                                               .arg(a.compared)
                                               .arg(a.first)));
    }
};

QTEST_APPLESS_MAIN(TestInitialFast)
#include "tst_grasp_initial_fast.moc"
