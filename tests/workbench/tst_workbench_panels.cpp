// The panels show what the solution holds, in the user's locale: results,
// the classroom's steps, a force over its limit, exports in the C locale.
// The parameters form: tst_workbench_parameters.cpp.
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
#include "document/HandTrack.h"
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
using test::num;
using widgets::GraspDocument;

class WorkbenchPanels : public test::PanelSuite {
    Q_OBJECT
private slots:
    void resultsShowTheSolution() {
        widgets::ResultsPanel panel;
        panel.showDocument(doc_.get());
        const grasp::ForceSolution& s = doc_->solution();
        QVERIFY(s.k != 0.0);
        QCOMPARE(panel.summaryText("k"), num(s.k));
        QVERIFY(panel.summaryText("k").contains(','));  // German decimals
        QCOMPARE(panel.summaryText("angle"), num(s.displacement.angleRad * 180.0 / M_PI, 2));
        QCOMPARE(panel.summaryText("residual"), num(s.rigidityResidual * 1e3, 4));
        using R = widgets::ResultsPanel;
        for (int j = 0; j < 3; ++j) {
            QCOMPARE(panel.table()->item(R::FinalNorm, j)->text(), num(s.finalForce[j].norm()));
            QCOMPARE(panel.table()->item(R::ManipulationNorm, j)->text(),
                     num(s.manipulationForce[j].norm()));
            QCOMPARE(panel.table()->item(R::InternalNorm, j)->text(),
                     num((s.k * s.graspForce[j]).norm()));
            QCOMPARE(panel.table()->item(R::MarginDegree, j)->text(), num(s.marginsDegree[j], 2));
            QCOMPARE(panel.table()->item(R::LowerBound, j)->text(), num(s.kLowerBounds[j]));
            QCOMPARE(panel.table()->item(R::Critical, j)->text() == "yes",
                     s.criticalFinger == j + 1);
        }
    }

    // In a narrow dock (the Results dock of a 1024 px window in French is
    // about 310 px) the row captions wrap and the finger columns keep room
    // for a vector component such as "(-1,817;". Before, the captions kept
    // their one-line width and the columns showed "(...".
    void narrowResultsKeepTheNumbers() {
        widgets::ResultsPanel panel;
        panel.showDocument(doc_.get());
        panel.resize(340, 700);
        panel.show();
        QVERIFY(QTest::qWaitForWindowExposed(&panel));
        QTableWidget* t = panel.table();
        QHeaderView* header = t->verticalHeader();
        QVERIFY2(header->width() < header->sizeHint().width(),
                 qPrintable(QString("captions %1 px of %2")
                                .arg(header->width())
                                .arg(header->sizeHint().width())));
        const QFontMetrics fm = t->fontMetrics();
        const int component = fm.horizontalAdvance(num(-1.817) + "; ");
        for (int c = 0; c < 3; ++c)
            QVERIFY2(t->columnWidth(c) >= component,
                     qPrintable(QString("finger %1: %2 px for %3 px")
                                    .arg(c + 1)
                                    .arg(t->columnWidth(c))
                                    .arg(component)));
        // Every wrapped caption fits its row.
        const QFontMetrics hm = header->fontMetrics();
        for (int r = 0; r < t->rowCount(); ++r) {
            const QString text = t->verticalHeaderItem(r)->text();
            const int need =
                hm.boundingRect(QRect(0, 0, header->width() - 12, 1 << 20), Qt::TextWordWrap, text)
                    .height();
            QVERIFY2(
                t->rowHeight(r) >= need,
                qPrintable(QString("%1: %2 px for %3").arg(text).arg(t->rowHeight(r)).arg(need)));
        }
        // Wide again, the captions take one line each.
        panel.resize(900, 700);
        QTRY_COMPARE(header->width(), header->sizeHint().width());
        // A larger font (projector mode) sizes the rows for itself.
        QFont big = panel.font();
        big.setPointSizeF(big.pointSizeF() * 2);
        panel.setFont(big);
        QTRY_COMPARE(t->rowHeight(widgets::ResultsPanel::Final),
                     3 * QFontMetrics(big).lineSpacing() + 8);
        QTRY_COMPARE(header->width(), header->sizeHint().width());
    }

    // A light object's forces keep three significant digits: a 0.1 g can
    // (forces about 3e-4 N) read 0,000 in every cell.
    void lightObjectForcesKeepTheirDigits() {
        scene::Scene sc = doc_->scene();
        sc.object.massKg = 1e-4;
        doc_->setScene(sc);
        const grasp::ForceSolution& s = doc_->solution();
        QVERIFY(s.feasible);
        widgets::ResultsPanel panel;
        panel.showDocument(doc_.get());
        using R = widgets::ResultsPanel;
        const QLocale de(QLocale::German, QLocale::Germany);
        for (int j = 0; j < 3; ++j) {
            const double shown = de.toDouble(panel.table()->item(R::FinalNorm, j)->text());
            const double norm = s.finalForce[j].norm();
            QVERIFY2(norm < 1e-2 && std::abs(shown - norm) <= 5e-3 * norm,
                     qPrintable(panel.table()->item(R::FinalNorm, j)->text()));
        }
        QVERIFY(!panel.table()->item(R::Manipulation, 0)->text().startsWith("(0,000;"));
        QVERIFY(std::abs(de.toDouble(panel.summaryText("k")) - s.k) <= 5e-3 * s.k);
        // The view's legend too (it read "k = 0.000 N").
        QCOMPARE(GraspDocument::forceDecimals(s),
                 panel.summaryText("k").size() - panel.summaryText("k").indexOf(',') - 1);
        QVERIFY(GraspDocument::forceDecimals(s) > 3);
    }

    // A long reason for an infeasible step wraps in the summary and gets the
    // height of its lines (its second line was cut off at 1280 x 800).
    void longReasonIsShownWhole() {
        scene::Scene sc = doc_->scene();
        sc.fingers[0].maxForceNewton = 0.5;
        doc_->setScene(sc);
        QVERIFY(!doc_->solution().feasible);
        widgets::ResultsPanel panel;
        panel.showDocument(doc_.get());
        panel.resize(330, 700);
        panel.show();
        QVERIFY(QTest::qWaitForWindowExposed(&panel));
        auto* label = panel.findChild<QLabel*>("feasible");
        QVERIFY(label);
        QVERIFY2(label->text().size() > 40, qPrintable(label->text()));
        QTRY_VERIFY2(label->height() >= label->heightForWidth(label->width()),
                     qPrintable(QString("%1 px for %2")
                                    .arg(label->height())
                                    .arg(label->heightForWidth(label->width()))));
        QVERIFY(label->heightForWidth(label->width()) >
                label->fontMetrics().lineSpacing() * 3 / 2);  // two lines or more
    }

    // A round-off residue is shown as 0, not -0,000; a small value that
    // survives the rounding keeps its sign.
    void numbersThatRoundToZeroHaveNoSign() {
        QCOMPARE(widgets::formatNumber(-3e-17), QString("0,000"));
        QCOMPARE(widgets::formatNumber(-0.0004), QString("0,000"));
        QCOMPARE(widgets::formatNumber(-0.0006), QString("-0,001"));
        QCOMPARE(widgets::formatNumber(-0.004, 2), QString("0,00"));
        QCOMPARE(widgets::formatNumber(-0.006, 2), QString("-0,01"));
        QCOMPARE(widgets::formatVector({-1e-18, 0.8, -2.0}), QString("(0,000; 0,800; -2,000)"));
    }

    // Images are written like the text exports: whole or not at all, the
    // format from the suffix, and a failure names the file and the reason.
    void imageFilesAreReplacedWholeOrNotAtAll() {
        QTemporaryDir dir;
        const QString png = dir.filePath("shot.png"), jpg = dir.filePath("shot.jpg");
        QImage image(40, 30, QImage::Format_RGB32);
        image.fill(QColor(10, 200, 30));
        QString error;
        QVERIFY2(widgets::writeImageFile(image, png, &error), qPrintable(error));
        QVERIFY2(widgets::writeImageFile(image, jpg, &error), qPrintable(error));
        QCOMPARE(QImageReader(png).format(), QByteArray("png"));
        QCOMPARE(QImageReader(jpg).format(), QByteArray("jpeg"));
        QCOMPARE(QImage(png).pixelColor(5, 5), QColor(10, 200, 30));
        // A failed write leaves the previous file as it was, and no temporary.
        const QByteArray before = [&] {
            QFile f(png);
            return f.open(QIODevice::ReadOnly) ? f.readAll() : QByteArray();
        }();
        QVERIFY(!widgets::writeImageFile(QImage(), png, &error));
        QVERIFY2(error.contains("shot.png"), qPrintable(error));
        QFile after(png);
        QVERIFY(after.open(QIODevice::ReadOnly));
        QCOMPARE(after.readAll(), before);
        QCOMPARE(QDir(dir.path()).entryList(QDir::Files), (QStringList{"shot.jpg", "shot.png"}));
        QVERIFY(!widgets::writeImageFile(image, dir.filePath("missing/shot.png"), &error));
        QVERIFY2(error.contains("missing/shot.png"), qPrintable(error));
    }

    void stepThroughShowsTheSolutionNumbers() {
        widgets::ClassroomPanel panel;
        panel.showDocument(doc_.get());
        QCOMPARE(panel.stepCount(), 8);  // the default scene has a hand: step 8, its torques
        const grasp::ForceSolution& s = doc_->solution();
        panel.setCurrentStep(7);
        const widgets::HandTrack& hand = *doc_->hand();
        for (int q = 0; q < hand.model().dof(); ++q)
            QVERIFY2(panel.detailText().contains(
                         QStringLiteral("%1: \u03c4 = %2 N·m")
                             .arg(QString::fromStdString(hand.model().movingJoint(q).name),
                                  num(hand.frame().torque[q], 3))),
                     qPrintable(panel.detailText()));
        panel.setCurrentStep(6);
        QVERIFY2(panel.detailText().contains("k = " + num(s.k)), qPrintable(panel.detailText()));
        for (int j = 0; j < 3; ++j)
            QVERIFY(panel.detailText().contains(
                QString("a%1 = %2").arg(j + 1).arg(num(s.kLowerBounds[j], 4))));
        // The units after c1 and c2 (it read "N\u00c2\u00b2", UTF-8 taken as Latin-1).
        panel.setCurrentStep(5);
        QVERIFY2(panel.detailText().contains(QString::fromUtf8("c2_1 = ")) &&
                     panel.detailText().contains(QString::fromUtf8(" N²")),
                 qPrintable(panel.detailText()));
        QVERIFY(!panel.detailText().contains(QChar(0x00c2)));
        panel.setCurrentStep(1);
        QVERIFY(panel.detailText().contains("eqs 7"));
        QVERIFY(panel.detailText().contains(num(doc_->tracker()->initial().lambda.x(), 5)));
    }

    // A force over its limit is said with numbers that differ: both rounded
    // to one decimal, 2.2409 N against a 2.2406 N limit read "needs 2,2 N,
    // its limit is 2,2 N".
    void forceLimitNumbersDiffer() {
        const grasp::ForceSolution& s = doc_->solution();
        QVERIFY(s.feasible);
        int j = 0;
        for (int i = 1; i < 3; ++i)
            if (s.finalForce[i].norm() > s.finalForce[j].norm()) j = i;
        const double needed = s.finalForce[j].norm(), limit = needed - 3e-4;
        scene::Scene sc = doc_->scene();
        for (auto& f : sc.fingers) f.maxForceNewton = limit;
        doc_->setScene(sc);
        QCOMPARE(doc_->solution().failure, grasp::StepFailure::OverForceLimit);
        widgets::ResultsPanel panel;
        panel.showDocument(doc_.get());
        const QString text = panel.summaryText("feasible");
        const QRegularExpression re("needs ([-0-9,]+) N, its limit is ([-0-9,]+) N");
        const QRegularExpressionMatch m = re.match(text);
        QVERIFY2(m.hasMatch(), qPrintable(text));
        QVERIFY2(m.captured(1) != m.captured(2), qPrintable(text));
        // Each is its value rounded to the decimals shown.
        const int decimals = int(m.captured(1).size() - m.captured(1).indexOf(',') - 1);
        const QLocale de(QLocale::German, QLocale::Germany);
        QVERIFY(std::abs(de.toDouble(m.captured(1)) - doc_->solution().failingForceNewton) <=
                0.5 * std::pow(10, -decimals));
        QVERIFY(std::abs(de.toDouble(m.captured(2)) - limit) <= 0.5 * std::pow(10, -decimals));
    }

    // With no feasible initial grasp there is no grasping force: step 2 says
    // so (it showed lambda = 0 and "objective = 0,000000", a perfect optimum),
    // and the cones have no margin to colour (they were green, "room to spare").
    void infeasibleInitialGraspShowsNoNumbers() {
        scene::Scene sc = doc_->scene();
        for (auto& c : sc.contacts) {
            const Eigen::Vector3d flat = c.normalInward.normalized();
            c.normalInward = (flat + Eigen::Vector3d::UnitZ())
                                 .normalized();  // 45 degrees out of the contact plane
        }
        sc.friction.mu0 = 0.3;
        doc_->setScene(sc);
        QVERIFY(doc_->tracker());
        QVERIFY(!doc_->tracker()->initial().feasible);
        widgets::ClassroomPanel panel;
        panel.showDocument(doc_.get());
        panel.setCurrentStep(1);
        const QString detail = panel.detailText();
        QVERIFY2(detail.contains("no feasible initial grasp"), qPrintable(detail));
        QVERIFY2(!detail.contains("objective"), qPrintable(detail));
        for (const auto& f : doc_->viewState().fingers) QVERIFY(std::isnan(f.marginRatio));
        // Feasible again: every cone has its margin.
        QString error;
        QVERIFY(
            doc_->loadScene(TRIGRASP_SOURCE_DIR "/assets/scenes/default.trigrasp.json", &error));
        for (const auto& f : doc_->viewState().fingers) QVERIFY(std::isfinite(f.marginRatio));
    }

    void comparisonsShowVariantsAndTable1() {
        widgets::ComparisonsView view;
        view.show();
        view.showDocument(doc_.get());
        const QTableWidget* v = view.variants();
        QVERIFY(v->rowCount() >= 9);
        int kRow = -1;
        for (int r = 0; r < v->rowCount(); ++r)
            if (v->item(r, 0)->text() == "k (N)") kRow = r;
        QVERIFY(kRow >= 0);
        QCOMPARE(v->item(kRow, 1)->text(), num(doc_->solution().k));
        // The times are means of many calls, not one cold call each; the
        // closed form, far faster, is called more often in the same 2 ms.
        const QRegularExpression timing("mean of (\\d+) and (\\d+) calls");
        QRegularExpressionMatch m;
        for (int r = 0; r < v->rowCount() && !m.hasMatch(); ++r)
            m = timing.match(v->item(r, 0)->text());
        QVERIFY(m.hasMatch());
        QVERIFY2(m.captured(1).toInt() > m.captured(2).toInt() && m.captured(2).toInt() >= 1,
                 qPrintable(m.captured(0)));
        // A drag redraws the view every frame: the timing is not taken again
        // for each (4 ms of calls a frame), the other rows follow the state.
        int timingRow = -1;
        for (int r = 0; r < v->rowCount(); ++r)
            if (timing.match(v->item(r, 0)->text()).hasMatch()) timingRow = r;
        const QString timed = v->item(timingRow, 1)->text() + v->item(timingRow, 2)->text();
        doc_->translate({0.001, 0.0, 0.0});
        view.showDocument(doc_.get());
        QCOMPARE(v->item(timingRow, 1)->text() + v->item(timingRow, 2)->text(), timed);
        QCOMPARE(v->item(kRow, 1)->text(), num(doc_->solution().k));
        const QTableWidget* ops = view.operations();
        bool total = false;
        for (int r = 0; r < ops->rowCount(); ++r)
            if (ops->item(r, 0)->text() == "total") {
                total = true;
                QCOMPARE(ops->item(r, 2)->text(),
                         QString("232 / 215"));  // the paper's Table 1 total
                // It says what it leaves out: the triad path that measured tips take.
                QVERIFY(ops->item(r, 0)->toolTip().contains("Not in it: rotation_triad"));
            }
        QVERIFY(total);
    }

    void exportsUseTheCLocale() {
        const grasp::ForceSolution& s = doc_->solution();
        const QStringList lines = widgets::forcesCsv(s).split('\n', Qt::SkipEmptyParts);
        QCOMPARE(lines.size(), 4);
        // The columns say what they hold: k fg, the internal force (they were
        // headed fg_x .. fg_z, which trigrasp-cli calls the unscaled fg).
        QVERIFY2(lines[0].startsWith("finger,fm_x,fm_y,fm_z,kfg_x,kfg_y,kfg_z,ff_x"),
                 qPrintable(lines[0]));
        for (int j = 0; j < 3; ++j) {
            const QStringList f = lines[j + 1].split(',');
            QCOMPARE(f.size(), 15);
            for (int i = 0; i < 3; ++i)  // 12 significant digits
                QVERIFY(std::abs(f[4 + i].toDouble() - s.k * s.graspForce[j][i]) <=
                        1e-11 * s.k * s.graspForce[j].norm());
            QVERIFY(std::abs(f[10].toDouble() - s.finalForce[j].norm()) < 1e-9);
            QVERIFY(std::abs(f[13].toDouble() - s.kLowerBounds[j]) < 1e-9);
        }
        const QJsonObject json = widgets::solutionToJson(s);
        QCOMPARE(json.value("k").toDouble(), s.k);
        QCOMPARE(json.value("critical_finger").toInt(), s.criticalFinger);
        QVERIFY(json.value("limit_finger").isNull());  // no force limits here
        // The keys and nulls of a trigrasp-cli solve step: at rest there is no
        // axis and no axis point ([0, 0, 0] read as an axis through the origin),
        // no critical finger when k = 0.
        grasp::ForceSolution rest = s;
        rest.displacement.hasAxis = rest.displacement.hasAxisPoint = false;
        rest.criticalFinger = 0;
        const QJsonObject atRest = widgets::solutionToJson(rest);
        const QJsonObject d = atRest.value("displacement").toObject();
        QVERIFY(d.value("axis").isNull() && d.value("axis_point").isNull());
        QVERIFY(atRest.value("critical_finger").isNull() &&
                atRest.value("failing_finger").isNull());
        for (const char* key : {"angle", "translation_along_axis", "case", "rotation"})
            QVERIFY2(d.contains(key), key);
        QCOMPARE(atRest.value("rigidity_residual").toDouble(), s.rigidityResidual);

        widgets::SolutionHistory history(2);
        for (int i = 0; i < 3; ++i) history.append(s);
        QCOMPARE(int(history.samples().size()), 2);
        const QStringList rows = history.toCsv().split('\n', Qt::SkipEmptyParts);
        QCOMPARE(rows.size(), 3);
        QVERIFY(rows[1].startsWith("1,"));
        QVERIFY(std::abs(rows[1].split(',')[1].toDouble() - s.k) < 1e-9);
    }
};

QTEST_MAIN(WorkbenchPanels)
#include "tst_workbench_panels.moc"
