// The classroom step-through shows the same numbers as `trigrasp-cli solve`
// for the same state: the document's grasp, tilted and lifted, written as a
// trigrasp.problem/1 file and solved by the command-line tool.
#include <QApplication>
#include <QJsonArray>
#include <QJsonDocument>
#include <QJsonObject>
#include <QProcess>
#include <QTemporaryDir>
#include <QtTest>

#include "document/GraspDocument.h"
#include "panels/Format.h"
#include "panels/PipelineSteps.h"

using namespace trigrasp;

namespace {

QJsonArray json(const Eigen::Vector3d& v) { return {v.x(), v.y(), v.z()}; }

Eigen::Vector3d vec(const QJsonValue& v) {
    const QJsonArray a = v.toArray();
    return {a[0].toDouble(), a[1].toDouble(), a[2].toDouble()};
}

}  // namespace

class StepVsCliTest : public QObject {
    Q_OBJECT
private slots:
    void stepThroughMatchesSolve() {
        widgets::GraspDocument doc;
        QString error;
        QVERIFY2(
            doc.loadScene(
                QStringLiteral(TRIGRASP_SOURCE_DIR "/assets/scenes/default.trigrasp.json"), &error),
            qPrintable(error));
        doc.translate(Eigen::Vector3d(0, 0, 0.04));
        doc.rotateAboutCentre(Eigen::Vector3d(1, 0.5, 0).normalized(), 0.6);
        QVERIFY(doc.hasSolution());
        const grasp::GraspSpec& spec = doc.tracker()->spec();

        QJsonArray contacts, tips, wrench;
        for (const auto& c : spec.contacts)
            contacts.append(
                QJsonObject{{"position", json(c.position)}, {"normal", json(c.normalInward)}});
        for (const auto& t : doc.tipsNow()) tips.append(json(t));
        const grasp::Wrench w = doc.requiredWrench();
        for (int i = 0; i < 6; ++i) wrench.append(w[i]);
        const QJsonObject problem{
            {"format", "trigrasp.problem/1"},
            {"friction", QJsonObject{{"mu0", spec.friction.mu0},
                                     {"safety_factor", spec.friction.safetyFactor}}},
            {"contacts", contacts},
            {"steps", QJsonArray{QJsonObject{{"fingertips", tips}, {"wrench", wrench}}}}};
        QTemporaryDir dir;
        const QString input = dir.filePath("state.problem.json");
        QFile f(input);
        QVERIFY(f.open(QIODevice::WriteOnly));
        f.write(QJsonDocument(problem).toJson());
        f.close();

        QProcess cli;
        cli.start(QStringLiteral(TRIGRASP_BINARY_DIR "/bin/trigrasp-cli"),
                  {"solve", "--input", input});
        QVERIFY(cli.waitForFinished(60000));
        QCOMPARE(cli.exitCode(), 0);
        const QJsonObject solution = QJsonDocument::fromJson(cli.readAllStandardOutput()).object();
        QVERIFY(solution["feasible"].toBool());
        const QJsonObject step = solution["steps"].toArray()[0].toObject();

        widgets::PipelineState state{doc.tracker(), doc.tipsNow(), doc.requiredWrench(),
                                     &doc.solution()};
        const auto steps = widgets::pipelineSteps(state);
        QVERIFY(steps.size() >= 7);
        const QString squeeze = steps[6].numbers.join('\n');
        const QString bounds = steps[5].numbers.join('\n');
        const QString manipulation = steps[2].numbers.join('\n');
        // The solve output, formatted as the step-through formats its numbers.
        QVERIFY2(squeeze.contains(
                     QStringLiteral("k = %1 N").arg(widgets::formatNumber(step["k"].toDouble()))),
                 qPrintable(squeeze));
        const QJsonArray ff = step["final_force"].toArray(),
                         fm = step["manipulation_force"].toArray();
        const QJsonArray a = step["k_lower_bounds"].toArray();
        for (int j = 0; j < 3; ++j) {
            QVERIFY2(squeeze.contains(widgets::formatVector(vec(ff[j]), 4)), qPrintable(squeeze));
            QVERIFY2(manipulation.contains(widgets::formatVector(vec(fm[j]), 4)),
                     qPrintable(manipulation));
            QVERIFY2(bounds.contains(QStringLiteral("a%1 = %2")
                                         .arg(j + 1)
                                         .arg(widgets::formatNumber(a[j].toDouble(), 4))),
                     qPrintable(bounds));
        }
        // Not a vacuous match: the tilted state's k differs from the untilted grasp's.
        widgets::GraspDocument upright;
        QVERIFY(upright.loadScene(
            QStringLiteral(TRIGRASP_SOURCE_DIR "/assets/scenes/default.trigrasp.json"), &error));
        QVERIFY(widgets::formatNumber(upright.solution().k) !=
                widgets::formatNumber(step["k"].toDouble()));
    }
};

int main(int argc, char** argv) {
    QApplication app(argc, argv);
    StepVsCliTest t;
    return QTest::qExec(&t, argc, argv);
}

#include "tst_step_vs_cli.moc"
