// Operation counts of the per-frame pipeline (trigrasp-cli opcount): measured
// on the counting scalar, the exact method's worst path stays within the
// paper's Table 1 totals, and the total is the sum of its stages.
#include <QtTest>
#include <algorithm>
#include <map>

#include "grasp/OpCount.h"

using namespace trigrasp::grasp;

class TestGraspOpCount : public QObject {
    Q_OBJECT
private slots:
    void totalWithinThePapersTable() {
        const std::vector<StageCount> rows = measureOperationCounts();
        std::map<std::string, StageCount> by;
        for (const auto& r : rows) by[r.stage] = r;
        for (const char* s : {"manipulation_force", "rotation_general", "rotation_translation",
                              "rotation_axis_in_plane", "rotation_axis_along_edge",
                              "grasping_force", "internal_force", "total"}) {
            QVERIFY2(by.count(s), s);
            QVERIFY2(by[s].paper.has_value(), s);
        }
        long worstMul = 0, worstAdd = 0;
        for (const char* s : {"rotation_general", "rotation_translation", "rotation_axis_in_plane",
                              "rotation_axis_along_edge"}) {
            worstMul = std::max(worstMul, by[s].project.mul);
            worstAdd = std::max(worstAdd, by[s].project.add);
        }
        const OpCounts& t = by["total"].project;
        QCOMPARE(t.mul, by["manipulation_force"].project.mul + worstMul +
                            by["grasping_force"].project.mul + by["internal_force"].project.mul);
        QCOMPARE(t.add, by["manipulation_force"].project.add + worstAdd +
                            by["grasping_force"].project.add + by["internal_force"].project.add);
        const OpCounts& paper = *by["total"].paper;
        QCOMPARE(paper.mul, 232L);
        QCOMPARE(paper.add, 215L);
        QVERIFY2(t.mul <= paper.mul, qPrintable(QString("%1 mul").arg(t.mul)));
        QVERIFY2(t.add <= paper.add, qPrintable(QString("%1 add").arg(t.add)));
        QVERIFY(t.sqrt <= paper.sqrt);
        // the forces need no trigonometry: angle and axis are display only
        QCOMPARE(t.trig, 0L);
    }
};

QTEST_APPLESS_MAIN(TestGraspOpCount)
#include "tst_grasp_opcount.moc"
