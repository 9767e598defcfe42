// The parameters form: edits change the solution, out-of-range values are
// refused with a reason, a shown value is never one that is refused, the
// object's unit and size, a moved box is collided with.
#include <QComboBox>
#include <QHeaderView>
#include <QImageReader>
#include <QLabel>
#include <QLineEdit>
#include <QLocale>
#include <QRegularExpression>
#include <QTableWidget>
#include <QWheelEvent>
#include <QtTest>

#include "../support/PanelsFixture.h"
#include "document/GraspDocument.h"
#include "panels/ClassroomPanel.h"
#include "panels/ComparisonsView.h"
#include "panels/Format.h"
#include "panels/NumberField.h"
#include "panels/ParametersPanel.h"
#include "panels/PipelineSteps.h"
#include "panels/ResultsPanel.h"
#include "panels/SolutionExport.h"
#include "panels/SolutionHistory.h"

using namespace trigrasp;
using test::commit;
using test::num;

class WorkbenchParameters : public test::PanelSuite {
    Q_OBJECT
private slots:
    void parameterEditsChangeTheSolution() {
        widgets::ParametersPanel panel;
        panel.showScene(doc_->scene());
        connect(&panel, &widgets::ParametersPanel::sceneEdited, doc_.get(),
                [this](const scene::Scene& s) { doc_->setScene(s); });
        const double k0 = doc_->solution().k;
        commit(panel, "mu0", num(0.5));
        QCOMPARE(doc_->scene().friction.mu0, 0.5);
        QVERIFY(doc_->solution().k != k0);
        QVERIFY(panel.field("mu0")->reason().isEmpty());

        commit(panel, "mass", num(1.2));
        QCOMPARE(doc_->scene().object.massKg.value_or(0), 1.2);
    }

    // A capsule no longer than its two end caps (length < 2 radius) ended the
    // program: the collision world threw from inside the edit's slot. The
    // fields refuse it against the other field's value, and the document
    // refuses it too, unchanged.
    void capsuleShorterThanItsCapsIsRefused() {
        widgets::ParametersPanel panel;
        panel.showScene(doc_->scene());
        const double radius = doc_->scene().fingers[0].capsuleRadius,
                     length = doc_->scene().fingers[0].capsuleLength;
        QVERIFY(length > 4 * radius);  // room on both sides for the edits below
        int edits = 0;
        connect(&panel, &widgets::ParametersPanel::sceneEdited, this, [&] { ++edits; });
        commit(panel, "finger1.radius", num(0.6 * length, 4));
        QCOMPARE(edits, 0);
        QVERIFY2(panel.field("finger1.radius")->reason().contains(QLocale().toString(length / 2)),
                 qPrintable(panel.field("finger1.radius")->reason()));
        commit(panel, "finger2.length", num(1.5 * radius, 4));
        QCOMPARE(edits, 0);
        QVERIFY2(panel.field("finger2.length")->reason().contains(QLocale().toString(2 * radius)),
                 qPrintable(panel.field("finger2.length")->reason()));
        // Exactly at the limit, and a longer capsule, are taken.
        commit(panel, "finger1.radius", num(length / 2, 4));
        QCOMPARE(edits, 1);
        commit(panel, "finger2.length", num(2 * radius, 4));
        QCOMPARE(edits, 2);

        scene::Scene bad = doc_->scene();
        bad.fingers[2].capsuleRadius = 0.6 * bad.fingers[2].capsuleLength;
        const scene::Scene before = doc_->scene();
        const double k = doc_->solution().k;
        QVERIFY_THROWS_EXCEPTION(std::exception, doc_->setScene(bad));
        QCOMPARE(doc_->scene().fingers[2].capsuleRadius, before.fingers[2].capsuleRadius);
        QCOMPARE(doc_->solution().k, k);
        const Eigen::Vector3d centre = doc_->worldFromObject() * doc_->centreOfMassObject();
        QVERIFY(doc_->pickSurface(centre + Eigen::Vector3d(0, 0, 1), Eigen::Vector3d(0, 0, -1))
                    .has_value());
    }

    // The object's unit is chosen in the Object group: the named units, the
    // current one selected, and a scene's scale that is none of them shown
    // as its number in the user's locale, an item only while it is the
    // scene's. The wheel over the chooser scrolls the column instead of
    // rescaling the object, unless the chooser has the focus.
    void unitChooserShowsTheSceneUnit() {
        widgets::ParametersPanel panel;
        panel.showScene(doc_->scene());
        auto* unit = panel.findChild<QComboBox*>("unit");
        QVERIFY2(unit, "the parameters panel has no unit chooser");
        QCOMPARE(unit->count(), 4);
        QCOMPARE(unit->currentData().toDouble(), 0.001);  // the default scene is in millimetres
        QCOMPARE(unit->currentText(), QStringLiteral("millimetre (mm)"));
        QList<double> scales;
        for (int i = 0; i < unit->count(); ++i) scales << unit->itemData(i).toDouble();
        QCOMPARE(scales, (QList<double>{1.0, 0.0254, 0.01, 0.001}));

        scene::Scene s = doc_->scene();
        s.object.unitScale = 0.005;
        panel.showScene(s);
        QCOMPARE(unit->count(), 5);
        QCOMPARE(unit->currentText(),
                 QStringLiteral("custom: 0,005 m per unit"));  // German decimals
        s.object.unitScale = 0.0254;
        panel.showScene(s);
        QCOMPARE(unit->count(), 4);
        QCOMPARE(unit->currentText(), QStringLiteral("inch (in)"));

        int activated = 0;
        connect(unit, &QComboBox::activated, this, [&] { ++activated; });
        panel.resize(400, 300);
        panel.show();
        QVERIFY(QTest::qWaitForWindowExposed(&panel));
        const QPoint centre = unit->rect().center();
        QWheelEvent wheel(centre, unit->mapToGlobal(centre), {}, {0, -120}, Qt::NoButton,
                          Qt::NoModifier, Qt::NoScrollPhase, false);
        QApplication::sendEvent(unit, &wheel);
        QCOMPARE(activated, 0);
        QCOMPARE(unit->currentText(), QStringLiteral("inch (in)"));
        // Focus needs an active window (the platform may not activate a new one by itself).
        panel.activateWindow();
        QVERIFY(QTest::qWaitForWindowActive(&panel));
        unit->setFocus();
        QTRY_VERIFY(unit->hasFocus());
        QWheelEvent focused(centre, unit->mapToGlobal(centre), {}, {0, -120}, Qt::NoButton,
                            Qt::NoModifier, Qt::NoScrollPhase, false);
        QApplication::sendEvent(unit, &focused);
        QCOMPARE(activated, 1);  // a wheel turn on the focused chooser is a choice
    }

    // A box that moves (not one more or fewer) rebuilds the collision world.
    void movedBoxIsCollidedWith() {
        const auto touchesBox = [&] {
            for (const scene::CollisionPair& p : doc_->collisions())
                if (p.a.kind == scene::BodyKind::Box || p.b.kind == scene::BodyKind::Box)
                    return true;
            return false;
        };
        scene::Scene s = doc_->scene();
        scene::BoxDesc box;
        box.halfExtents = Eigen::Vector3d::Constant(0.02);
        box.worldFromBox.translation() = Eigen::Vector3d(5, 5, 0.02);  // far away
        s.environment.boxes.push_back(box);
        doc_->setScene(s);
        QVERIFY(!touchesBox());
        // onto the object's centre, where it crosses the object's surface
        const Eigen::Vector3d centre = doc_->worldFromObject() * doc_->centreOfMassObject();
        s.environment.boxes[0].worldFromBox.translation() = centre + Eigen::Vector3d(0.035, 0, 0);
        doc_->setScene(s);
        QVERIFY(touchesBox());
    }

    // A field never shows a value it would refuse: a safety factor of
    // 0.9996 showed "1,000" (three decimals), outside (0, 1). A value whose
    // rounding stays inside keeps the field's decimals.
    void roundingNeverShowsARefusedValue() {
        scene::Scene s = doc_->scene();
        s.friction.safetyFactor = 0.9996;
        widgets::ParametersPanel panel;
        panel.showScene(s);
        QCOMPARE(panel.field("sf")->editor()->text(), QString("0,9996"));
        s.friction.safetyFactor = 0.8996;
        panel.showScene(s);
        QCOMPARE(panel.field("sf")->editor()->text(), QString("0,900"));
    }

    // Enter in a field whose text is as shown keeps the exact value: the
    // shown text is rounded (0.41234567 kg shows 0,4123), and reading it
    // back replaced the mass and added an undo step.
    void enterOnTheShownTextKeepsTheValue() {
        scene::Scene s = doc_->scene();
        s.object.massKg = 0.41234567;
        widgets::ParametersPanel panel;
        panel.showScene(s);
        QCOMPARE(panel.field("mass")->editor()->text(), num(0.4123, 4));
        int edits = 0;
        connect(&panel, &widgets::ParametersPanel::sceneEdited, this, [&] { ++edits; });
        emit panel.field("mass")->editor()->editingFinished();
        QCOMPARE(edits, 0);
        QCOMPARE(*panel.field("mass")->value(), 0.41234567);
        commit(panel, "mass", num(0.5, 4));  // a real change still goes through
        QCOMPARE(edits, 1);
    }

    void outOfRangeIsRefusedWithTheReason() {
        widgets::ParametersPanel panel;
        panel.showScene(doc_->scene());
        int edits = 0;
        connect(&panel, &widgets::ParametersPanel::sceneEdited, this, [&] { ++edits; });
        commit(panel, "sf", num(1.5));
        QCOMPARE(edits, 0);
        QVERIFY2(panel.field("sf")->reason().contains(num(1.5)),
                 qPrintable(panel.field("sf")->reason()));
        commit(panel, "finger1.maxForce", "abc");
        QCOMPARE(edits, 0);
        QVERIFY(panel.field("finger1.maxForce")->reason().contains("abc"));
        commit(panel, "sf", num(0.8));
        QCOMPARE(edits, 1);
        QVERIFY(panel.field("sf")->reason().isEmpty());
    }

    // Empty object fields say what is used instead: the mass from the density
    // (or the default density) and the computed centre of mass; an override
    // starts from that centre.
    void emptyObjectFieldsShowWhatIsUsed() {
        widgets::ParametersPanel panel;
        scene::Scene s = doc_->scene();
        s.object.massKg.reset();
        s.object.densityKgPerM3.reset();
        s.object.centerOfMassOverride.reset();
        scene::MassProperties props;
        props.volume = 2e-4;
        props.centerOfMass = Eigen::Vector3d(0.043, 0, 0.015);
        panel.showComputed(props);
        panel.showScene(s);
        const auto placeholder = [&](const char* key) {
            return panel.field(key)->editor()->placeholderText();
        };
        QVERIFY2(placeholder("mass").contains(num(scene::objectMass(s.object, props), 4)),
                 qPrintable(placeholder("mass")));
        QVERIFY2(placeholder("density").contains(num(scene::kDefaultDensityKgPerM3, 1)),
                 qPrintable(placeholder("density")));
        QVERIFY2(placeholder("com.x").contains(num(0.043, 4)), qPrintable(placeholder("com.x")));
        QVERIFY(panel.field("com.x")->editor()->text().isEmpty());
        scene::Scene edited;
        connect(&panel, &widgets::ParametersPanel::sceneEdited, this,
                [&](const scene::Scene& e) { edited = e; });
        commit(panel, "com.y", num(0.01, 4));
        QVERIFY(edited.object.centerOfMassOverride.has_value());
        QVERIFY((*edited.object.centerOfMassOverride - Eigen::Vector3d(0.043, 0.01, 0.015)).norm() <
                1e-12);
        // with a mass given, the mass field holds it and the density is unused
        s.object.massKg = 0.3;
        panel.showScene(s);
        QVERIFY(placeholder("mass").isEmpty() ||
                panel.field("mass")->editor()->text() == num(0.3, 4));
        QVERIFY(!placeholder("density").contains(num(scene::kDefaultDensityKgPerM3, 1)));
    }
};

QTEST_MAIN(WorkbenchParameters)
#include "tst_workbench_parameters.moc"
