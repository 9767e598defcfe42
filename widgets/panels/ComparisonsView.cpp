#include "panels/ComparisonsView.h"

#include <QElapsedTimer>
#include <QEvent>
#include <QHBoxLayout>
#include <QHeaderView>
#include <QLabel>
#include <QTableWidget>
#include <QVBoxLayout>
#include <tuple>

#include "document/CoreText.h"
#include "document/GraspDocument.h"
#include "grasp/FullOptimum.h"
#include "grasp/OpCount.h"
#include "grasp/PaperVariants.h"
#include "panels/Format.h"

namespace trigrasp::widgets {
namespace {

void setRow(QTableWidget* t, int row, const QStringList& cells) {
    if (t->rowCount() <= row) t->setRowCount(row + 1);
    for (int c = 0; c < cells.size(); ++c) t->setItem(row, c, new QTableWidgetItem(cells[c]));
}

QString counts(const grasp::OpCounts& c) { return QStringLiteral("%1 / %2").arg(c.mul).arg(c.add); }

/// The mean time of one CALL in microseconds: after a first call, calls are
/// repeated, doubling their count, until they take 2 ms in all; RUNS gets
/// the count timed.
template <class Call>
double meanMicroseconds(Call&& call, int& runs) {
    constexpr qint64 kBudgetNs = 2'000'000;
    call();
    QElapsedTimer clock;
    for (int n = 1;; n *= 2) {
        clock.start();
        for (int i = 0; i < n; ++i) call();
        const qint64 ns = clock.nsecsElapsed();
        if (ns >= kBudgetNs || n >= (1 << 24)) {
            runs = n;
            return ns / 1e3 / n;
        }
    }
}

}  // namespace

ComparisonsView::ComparisonsView(QWidget* parent)
    : QWidget(parent),
      variants_(new QTableWidget(0, 4, this)),
      operations_(new QTableWidget(0, 3, this)),
      variantsTitle_(new QLabel(this)),
      operationsTitle_(new QLabel(this)) {
    variants_->setObjectName("variantsTable");
    operations_->setObjectName("operationsTable");
    for (QTableWidget* t : {variants_, operations_}) {
        t->setEditTriggers(QAbstractItemView::NoEditTriggers);
        t->horizontalHeader()->setSectionResizeMode(QHeaderView::Stretch);
        t->verticalHeader()->hide();
    }
    // Wrapped: in projector mode's large font a title on one line made the
    // window wider than a 1024-pixel projector.
    variantsTitle_->setWordWrap(true);
    operationsTitle_->setWordWrap(true);
    // Side by side, each table the panel's full height: stacked in the
    // bottom dock they showed one row at a time, even at 1600x1000.
    auto* layout = new QHBoxLayout(this);
    for (auto [title, table, stretch] :
         {std::tuple{variantsTitle_, variants_, 3}, std::tuple{operationsTitle_, operations_, 2}}) {
        auto* column = new QVBoxLayout;
        column->addWidget(title);
        column->addWidget(table, 1);
        layout->addLayout(column, stretch);
    }
    retranslate();
}

void ComparisonsView::changeEvent(QEvent* e) {
    if (e->type() == QEvent::LanguageChange) {
        retranslate();
        if (isVisible()) compute();
    }
    QWidget::changeEvent(e);
}

void ComparisonsView::retranslate() {
    variants_->setHorizontalHeaderLabels({tr("Quantity"), tr("Exact / closed form"),
                                          tr("Paper literal / full optimum"), tr("Difference")});
    //: multiplications / additions, as in the paper's Table 1
    operations_->setHorizontalHeaderLabels(
        {tr("Stage"), tr("Measured (mul / add)"), tr("Paper Table 1 (mul / add)")});
    variantsTitle_->setText(
        tr("The paper's literal variants and the full optimum, for the current state"));
    operationsTitle_->setText(tr("Operation counts per frame, measured on a counting scalar"));
    fillOperationCounts();
}

QString ComparisonsView::totalNote() {
    //: rotation_triad and diagnostics are row names of the table
    return tr(
        "total: the manipulation force, the worst of the paper's four rotation cases, the grasping "
        "force "
        "and the internal force, as the paper's Table 1 adds them. Not in it: rotation_triad (the "
        "fallback "
        "for tips that are not rigid to round-off, as measured tips are) and diagnostics (screw "
        "axis, "
        "residual, margins).");
}

void ComparisonsView::fillOperationCounts() {
    try {
        const std::vector<grasp::StageCount> rows = grasp::measureOperationCounts();
        for (std::size_t i = 0; i < rows.size(); ++i) {
            setRow(operations_, int(i),
                   {QString::fromStdString(rows[i].stage), counts(rows[i].project),
                    rows[i].paper ? counts(*rows[i].paper) : tr("\u2014")});
            // What the total adds up, where the eye is when it reads it.
            if (rows[i].stage == "total")
                for (int c = 0; c < 3; ++c) operations_->item(int(i), c)->setToolTip(totalNote());
        }
    } catch (const std::exception& e) {
        setRow(operations_, 0, {tr("unavailable"), errorText(e), QString()});
    }
}

void ComparisonsView::showDocument(const GraspDocument* doc) {
    doc_ = doc;
    if (isVisible()) compute();
}

void ComparisonsView::showEvent(QShowEvent* e) {
    QWidget::showEvent(e);
    timing_.reset();  // measured again for what is now shown
    compute();
}

void ComparisonsView::compute() {
    const GraspDocument* doc = doc_;
    variants_->setRowCount(0);
    if (!doc || !doc->hasSolution()) return;
    const grasp::ForceSolution& s = doc->solution();
    const grasp::Triple tips = doc->tipsNow();
    const grasp::Wrench w = doc->requiredWrench();
    const grasp::Friction& f = doc->tracker()->spec().friction;
    const double mu = f.mu0 * f.safetyFactor;
    int row = 0;
    grasp::Triple reduced;
    grasp::paperReducedManipulationT<double>(tips, w.head<3>(), w.tail<3>(), reduced);
    for (int j = 0; j < 3; ++j) {
        const double exact = s.manipulationForce[j].norm();
        const double rel = (reduced[j] - s.manipulationForce[j]).norm() / std::max(exact, 1e-12);
        //: fm: manipulation force; the paper's reduced scheme is eqs 21-24
        setRow(variants_, row++,
               {tr("|fm%1| (N), eq 13 vs reduced eqs 21–24").arg(j + 1), formatNumber(exact),
                formatNumber(reduced[j].norm()), tr("%1 %").arg(formatNumber(100 * rel, 1))});
    }
    const grasp::PaperK literal =
        grasp::paperLiteralK(s.manipulationForce, s.graspForce, s.normals, mu);
    for (int j = 0; j < 3; ++j)
        setRow(variants_, row++,
               {tr("bound a%1 (N), eqs 39–41").arg(j + 1),
                s.hasLowerBound[j] ? formatNumber(s.kLowerBounds[j]) : tr("none"),
                formatNumber(literal.bounds[j]),
                s.hasLowerBound[j] ? formatNumber(literal.bounds[j] - s.kLowerBounds[j])
                                   : tr("\u2014")});
    setRow(variants_, row++,
           {tr("k (N)"), formatNumber(s.k), formatNumber(literal.k),
            std::abs(literal.k - s.k) > 1e-9 * std::max(1.0, s.k) ? tr("differ") : tr("agree")});

    const auto optimum = [&] {
        return grasp::fullOptimum(tips, s.manipulationForce, s.normals, mu,
                                  s.k * doc->tracker()->initial().lambda);
    };
    grasp::FullOptimumResult opt = optimum();
    if (!timing_ || timedAt_.elapsed() >= 1000) {
        // One cold call measures the cache, not the method: each is repeated,
        // doubling the count, until the runs take 2 ms in all, and the mean shown.
        Timing t;
        grasp::ForceSolution again;
        t.closedUs =
            meanMicroseconds([&] { doc->tracker()->update(tips, w, again); }, t.closedRuns);
        t.optimumUs = meanMicroseconds([&] { opt = optimum(); }, t.optimumRuns);
        timing_ = t;
        timedAt_.start();
    }
    const Timing& t = *timing_;
    //: squeeze: the magnitude of the internal force |N lambda|, newtons
    setRow(variants_, row++,
           {tr("squeeze |N\u03bb| (N), closed form vs full optimum"),
            formatNumber(opt.startInternalNorm),
            opt.converged ? formatNumber(opt.internalNorm) : tr("not converged"),
            formatNumber(opt.startInternalNorm - opt.internalNorm)});
    //: mean time of one call in microseconds, measured now; %1 and %2 are how many calls were timed
    setRow(variants_, row++,
           {tr("time (\u00b5s), one full step vs the optimum (mean of %1 and %2 calls)")
                .arg(t.closedRuns)
                .arg(t.optimumRuns),
            formatNumber(t.closedUs, 3), formatNumber(t.optimumUs, 1),
            tr("\u00d7%1").arg(formatNumber(t.optimumUs / std::max(t.closedUs, 1e-6), 0))});
}

}  // namespace trigrasp::widgets
