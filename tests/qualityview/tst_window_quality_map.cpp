// The quality map in the main window: off by default; on, the colour of
// each surface sample is the colour of the measure computed for that
// sample (contact 1 there, the others where they are), on the scale from
// the map's lowest to its highest value; the dragged contact's own moves
// leave the map as it is, another contact's give a new one; the view's
// contact drags choose the finger.
#include <QAction>
#include <QMenu>
#include <QSignalSpy>
#include <cmath>

#include "../support/WindowFixture.h"
#include "EditController.h"
#include "QualityTools.h"
#include "qualityview/MeasureText.h"
#include "qualityview/QualityMap.h"
#include "qualityview/QualityMapBar.h"
#include "qualityview/QualityMapController.h"
#include "viewport/Viewport.h"

using namespace trigrasp;
using widgets::QualityMapController;

namespace {

bool waitForMap(QualityMapController& map) {
    return QTest::qWaitFor([&] { return !map.computing() && map.shownInput().has_value(); }, 30000);
}

}  // namespace

class WindowQualityMap : public QObject {
    Q_OBJECT

private slots:
    void initTestCase() { TRIGRASP_WINDOW_SUITE("TriGraspTest"); }

    void colourAtASampleIsItsMeasure() {
        auto doc = test::loadDefault();
        app::MainWindow w(doc.get(), nullptr, test::scratch("map-colour"));
        w.show();
        QVERIFY(QTest::qWaitForWindowExposed(&w));
        app::QualityTools& tools = *w.qualityTools();
        QualityMapController& map = *tools.map();
        QVERIFY(!tools.mapAction()->isChecked());
        QVERIFY(!doc->viewState().qualityMap.shown);
        tools.mapAction()->trigger();
        QVERIFY(waitForMap(map));
        QCOMPARE(map.measure(), QualityMapController::kDefaultMeasure);
        const widgets::QualityMapItem& item = doc->viewState().qualityMap;
        QVERIFY(item.shown);
        QVERIFY(tools.mapBar()->isVisible());
        const auto& samples = *map.shownInput()->samples;
        const auto& values = map.shownValues();
        QCOMPARE(samples.size(), std::size_t(3000));
        QCOMPARE(item.points->size(), samples.size() * 6);
        QVERIFY(values.high > values.low);  // the default grasp's map is not flat
        // The measure for a sample, computed here from the scene's own
        // contacts and friction with contact 1 at the sample.
        quality::WrenchSpace space;
        int finite = 0;
        for (std::size_t i = 0; i < samples.size(); i += 97) {
            quality::WrenchGrasp g = map.shownInput()->grasp;
            for (int c = 0; c < 3; ++c)
                QCOMPARE(g.contacts[c].position, doc->scene().contacts[c].position);
            QCOMPARE(g.mu, doc->scene().friction.mu0);
            g.contacts[0] = {samples[i].position, samples[i].normalInward};
            double expected = std::numeric_limits<double>::quiet_NaN();
            try {
                expected = space.evaluate(g).epsilonLinf;
                ++finite;
            } catch (const std::exception&) {
            }
            const double shown = values.values[i];
            QVERIFY(std::isnan(expected) ? std::isnan(shown) : shown == expected);
            const auto colour = widgets::mapColor(expected, values.low, values.high);
            for (int k = 0; k < 3; ++k) QCOMPARE((*item.points)[6 * i + 3 + k], colour[k]);
        }
        QVERIFY(finite > 20);
        // The scale's ends are the map's extreme values, and name them.
        QCOMPARE(tools.mapBar()->lowText(), widgets::formatMeasure(values.low));
        QCOMPARE(tools.mapBar()->highText(), widgets::formatMeasure(values.high));
        QVERIFY(tools.mapBar()->titleText().contains(widgets::measureTitle(map.measure())));
        tools.mapAction()->trigger();  // off
        QVERIFY(!doc->viewState().qualityMap.shown);
        QVERIFY(!tools.mapBar()->isVisible());
    }

    void mapFollowsTheOtherContacts() {
        auto doc = test::loadDefault();
        app::MainWindow w(doc.get(), nullptr, test::scratch("map-follows"));
        w.show();
        QVERIFY(QTest::qWaitForWindowExposed(&w));
        QualityMapController& map = *w.qualityTools()->map();
        w.qualityTools()->mapAction()->trigger();
        QVERIFY(waitForMap(map));
        const int version = doc->viewState().qualityMap.version;
        const std::vector<double> first = map.shownValues().values;
        QSignalSpy posted(&map, &QualityMapController::mapPosted);
        // Contact 1 (the map's) moved: the map stays.
        const auto& s = *map.shownInput()->samples;
        w.edits()->placeContact(0, {s[10].position, s[10].normalInward});
        QCOMPARE(posted.count(), 0);
        // Contact 2 moved: a new map for contact 1.
        const grasp::Contact c2 = doc->scene().contacts[1];
        w.edits()->placeContact(1,
                                {c2.position + 0.002 * Eigen::Vector3d::UnitZ(), c2.normalInward});
        QCOMPARE(posted.count(), 1);
        QVERIFY(QTest::qWaitFor(
            [&] { return !map.computing() && doc->viewState().qualityMap.version > version; },
            30000));
        QVERIFY(map.shownValues().values != first);
        // A drag of contact 3 in the view: the map is for it.
        emit w.viewport()->contactDragged(2, QVector3D(), QVector3D(0, 0, -1));
        QCOMPARE(map.finger(), 2);
        QVERIFY(QTest::qWaitFor([&] { return !map.computing() && map.shownInput()->finger == 2; },
                                30000));
        QVERIFY(w.qualityTools()->mapBar()->titleText().contains(QStringLiteral("3")));
        // Another measure from the View menu.
        QMenu* measures = w.qualityTools()->mapMeasureMenu();
        QCOMPARE(measures->actions().size(), int(widgets::kMapMeasures.size()));
        measures->actions()[3]->trigger();  // sigma_min
        QCOMPARE(map.measure(), quality::Measure::SigmaMin);
        QVERIFY(QTest::qWaitFor(
            [&] {
                return !map.computing() && map.shownInput()->measure == quality::Measure::SigmaMin;
            },
            30000));
    }
};

TRIGRASP_WINDOW_MAIN(WindowQualityMap)
#include "tst_window_quality_map.moc"
