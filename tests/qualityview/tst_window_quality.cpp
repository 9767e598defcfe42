// The Quality panel in the main window: it shows the numbers trigrasp-cli
// quality prints for the same scene (the default one, and after a contact
// was moved and the scene saved), follows the contacts, and computes the
// robust versions on demand with the fields' N, dmu, delta and seed.
#include <QComboBox>
#include <QDockWidget>
#include <QDoubleSpinBox>
#include <QLabel>
#include <QPushButton>
#include <QSignalSpy>
#include <QSpinBox>
#include <cmath>

#include "../support/CliRun.h"
#include "../support/WindowFixture.h"
#include "EditController.h"
#include "FileController.h"
#include "panels/Format.h"
#include "qualityview/MeasureText.h"
#include "qualityview/QualityPanel.h"

using namespace trigrasp;
using widgets::QualityPanel;

namespace {

// The panel's reading and the CLI's JSON come from the same functions
// (core/scenequality) on the same mesh: equal but for the JSON's
// shortest round-trip printing, exact for doubles.
void compareWithCli(QualityPanel& panel, const QJsonObject& cli) {
    const widgets::QualityReading& r = panel.reading();
    QVERIFY(r.ok);
    const double wrench[] = {r.wrench.epsilonL1, r.wrench.epsilonLinf, r.wrench.gwsVolume,
                             r.wrench.sigmaMin, r.wrench.isotropy};
    const char* keys[] = {"epsilon_l1", "epsilon_linf", "gws_volume", "sigma_min", "isotropy"};
    for (int i = 0; i < 5; ++i) {
        QCOMPARE(wrench[i], cli[keys[i]].toDouble());
        QCOMPARE(panel.valueText(keys[i]), widgets::formatMeasure(cli[keys[i]].toDouble()));
    }
    QCOMPARE(r.wrench.forceClosure, cli["force_closure"].toBool());
    QCOMPARE(panel.valueText("force_closure"),
             cli["force_closure"].toBool() ? QualityPanel::tr("yes") : QualityPanel::tr("no"));
    QCOMPARE(r.grasp.characteristicLength, cli["characteristic_length"].toDouble());
    QVERIFY(
        panel.valueText("characteristic_length")
            .contains(QLocale().toString(cli["characteristic_length"].toDouble() * 1000, 'f', 2)));
    QCOMPARE(r.grasp.mu, cli["mu"].toDouble());
    QCOMPARE(r.grasp.edges, cli["edges"].toInt());
    for (const char* key : {"k_star_per_weight", "max_force_per_weight", "holding_margin"}) {
        const auto m = quality::parseMeasure(key);
        const std::optional<double> v = quality::holdingValue(r.holding, *m);
        QCOMPARE(v.has_value(), !cli[key].isNull());
        if (v) QCOMPARE(*v, cli[key].toDouble());
        QCOMPARE(panel.valueText(key),
                 widgets::formatMeasure(cli[key].isNull() ? std::nullopt
                                                          : std::optional(cli[key].toDouble())));
    }
    for (int c = 0; c < 3; ++c) {
        const QJsonArray t =
            cli["contacts"].toArray()[c].toObject()["first_edge_tangent"].toArray();
        for (int k = 0; k < 3; ++k) QCOMPARE(r.wrench.firstEdgeTangent[c][k], t[k].toDouble());
        const Eigen::Vector3d v(t[0].toDouble(), t[1].toDouble(), t[2].toDouble());
        QCOMPARE(panel.valueText(QStringLiteral("first_edge_tangent_%1").arg(c + 1)),
                 widgets::formatVector(v, 3));
    }
}

/// The Quality dock in front, its first reading shown.
QualityPanel& showQuality(app::MainWindow& w) {
    if (!QTest::qWaitForWindowExposed(&w)) qFatal("the window was not shown");
    w.qualityDock()->show();
    w.qualityDock()->raise();
    QualityPanel& panel = *w.quality();
    if (!QTest::qWaitFor([&] { return !panel.computing() && panel.reading().ok; }, 20000))
        qFatal("no quality reading: %s", qPrintable(panel.statusText()));
    return panel;
}

}  // namespace

class WindowQuality : public QObject {
    Q_OBJECT

private slots:
    void initTestCase() { TRIGRASP_WINDOW_SUITE("TriGraspTest"); }

    void panelShowsTheCliNumbers() {
        auto doc = test::loadDefault();
        app::MainWindow w(doc.get(), nullptr, test::scratch("quality-default"));
        w.show();
        QualityPanel& panel = showQuality(w);
        const test::CliRun cli = test::runCli({"quality", test::kDefaultScene});
        QCOMPARE(cli.code, 0);
        compareWithCli(panel, cli.json);

        // Another cone: the CLI's --edges 16.
        panel.edgesBox()->setValue(16);
        QVERIFY(QTest::qWaitFor(
            [&] { return !panel.computing() && panel.reading().grasp.edges == 16; }, 20000));
        const test::CliRun cli16 = test::runCli({"quality", test::kDefaultScene, "--edges", "16"});
        QCOMPARE(cli16.code, 0);
        compareWithCli(panel, cli16.json);
    }

    void panelFollowsTheContacts() {
        auto doc = test::loadDefault();
        app::MainWindow w(doc.get(), nullptr, test::scratch("quality-moved"));
        w.show();
        QualityPanel& panel = showQuality(w);
        const double before = panel.reading().wrench.epsilonL1;
        // Contact 1 moved along the surface by a ray from outside, as a click would.
        const Eigen::Vector3d c = doc->worldFromObject() * doc->scene().contacts[0].position;
        const auto picked = doc->pickSurface(c + Eigen::Vector3d(0.05, 0.0, 0.015),
                                             Eigen::Vector3d(-1.0, 0.0, 0.0));
        QVERIFY(picked);
        w.edits()->placeContact(0, *picked);
        QVERIFY(QTest::qWaitFor(
            [&] {
                return !panel.computing() &&
                       panel.reading().grasp.contacts[0].position == picked->position;
            },
            20000));
        QVERIFY(panel.reading().wrench.epsilonL1 != before);
        const QString path = test::scratch("moved.trigrasp.json");
        QString error;
        QVERIFY2(w.files()->save(path, &error), qPrintable(error));
        const test::CliRun cli = test::runCli({"quality", path});
        QCOMPARE(cli.code, 0);
        // The saved file writes the contacts' coordinates with 17 digits: the same doubles.
        compareWithCli(panel, cli.json);
    }

    void robustOnDemandAsTheCli() {
        auto doc = test::loadDefault();
        app::MainWindow w(doc.get(), nullptr, test::scratch("quality-robust"));
        w.show();
        QualityPanel& panel = showQuality(w);
        panel.robustSamplesBox()->setValue(40);
        panel.robustDmuBox()->setValue(0.1);
        panel.robustDposBox()->setValue(2.0);  // mm
        panel.robustSeedBox()->setValue(7);
        panel.robustMeasureBox()->setCurrentIndex(
            panel.robustMeasureBox()->findData(int(quality::Measure::SigmaMin)));
        QCOMPARE(panel.valueText("mean"), QString());  // on demand only
        QSignalSpy shown(&panel, &QualityPanel::robustShown);
        QTest::mouseClick(panel.robustButton(), Qt::LeftButton);
        QVERIFY(shown.wait(60000) || shown.count() > 0);
        const test::CliRun cli =
            test::runCli({"quality", test::kDefaultScene, "--measure", "sigma_min", "--robust",
                          "40", "--dmu", "0.1", "--dpos", "0.002", "--seed", "7"});
        QCOMPARE(cli.code, 0);
        const QJsonObject robust = cli.json["robust"].toObject();
        QCOMPARE(panel.valueText("force_closure_probability"),
                 widgets::formatMeasure(robust["force_closure_probability"].toDouble()));
        QCOMPARE(panel.valueText("mean"), widgets::formatMeasure(robust["mean"].toDouble()));
        QCOMPARE(panel.valueText("quantile_05"),
                 widgets::formatMeasure(robust["quantile_05"].toDouble()));
    }
};

TRIGRASP_WINDOW_MAIN(WindowQuality)
#include "tst_window_quality.moc"
