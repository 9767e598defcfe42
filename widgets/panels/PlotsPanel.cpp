#include "panels/PlotsPanel.h"

#include <QChart>
#include <QChartView>
#include <QEvent>
#include <QGraphicsLayout>
#include <QHBoxLayout>
#include <QLineSeries>
#include <QLocale>
#include <QPainter>
#include <QPen>
#include <QValueAxis>
#include <algorithm>
#include <cmath>

#include "panels/SolutionExport.h"
#include "panels/SolutionHistory.h"
#include "viewport/FingerStyle.h"

namespace trigrasp::widgets {

PlotsPanel::PlotsPanel(SolutionHistory* history, QWidget* parent)
    : QWidget(parent), history_(history), k_(new QLineSeries) {
    auto* forces = new QChart;
    forces->addSeries(k_);
    auto* margins = new QChart;
    for (int j = 0; j < 3; ++j) {
        final_[j] = new QLineSeries;
        forces->addSeries(final_[j]);
        margins_[j] = new QLineSeries;
        margins->addSeries(margins_[j]);
    }
    // Each finger's series in its colour (viewport/FingerStyle.h), in both
    // plots: the final force's solid, the margin's dashed as the cone's rim.
    k_->setPen(QPen(QColor(30, 30, 30), 2));
    for (int j = 0; j < 3; ++j) {
        final_[j]->setPen(QPen(fingerColor(j + 1), 2));
        margins_[j]->setPen(QPen(fingerColor(j + 1), 2));
    }
    forcesView_ = makeView(forces);
    marginsView_ = makeView(margins);
    // Side by side: the panel docks at the bottom, wide and short, and two
    // stacked charts left each too little height for its axis labels (Qt
    // Charts elides them to "...").
    auto* layout = new QHBoxLayout(this);
    layout->setContentsMargins(0, 0, 0, 0);
    layout->addWidget(forcesView_);
    layout->addWidget(marginsView_);
    connect(history_, &SolutionHistory::changed, this, &PlotsPanel::refresh);
    retranslate();
    refresh();
}

void PlotsPanel::changeEvent(QEvent* e) {
    if (e->type() == QEvent::LanguageChange) retranslate();
    QWidget::changeEvent(e);
}

void PlotsPanel::retranslate() {
    k_->setName(tr("k"));
    for (int j = 0; j < 3; ++j) {
        final_[j]->setName(tr("|ff%1|").arg(j + 1));
        margins_[j]->setName(tr("finger %1").arg(j + 1));
    }
    forcesView_->chart()->setTitle(tr("Squeeze and final forces over the drag"));
    //: vertical axis of the force plot: newtons
    forcesView_->chart()->axes(Qt::Vertical).front()->setTitleText(tr("N"));
    marginsView_->chart()->setTitle(tr("Cone margins"));
    //: vertical axis of the margin plot: degrees to the safety cone's surface
    marginsView_->chart()->axes(Qt::Vertical).front()->setTitleText(tr("degrees"));
    for (QChartView* v : {forcesView_, marginsView_}) {
        v->chart()->axes(Qt::Horizontal).front()->setTitleText(tr("step"));
        v->chart()->setLocale(QLocale());
    }
}

QChartView* PlotsPanel::makeView(QChart* chart) {
    auto* x = new QValueAxis;
    x->setLabelFormat("%.0f");  // "%d" shows nothing once numbers are localised
    auto* y = new QValueAxis;
    chart->addAxis(x, Qt::AlignBottom);
    chart->addAxis(y, Qt::AlignLeft);
    for (auto* s : chart->series()) {
        s->attachAxis(x);
        s->attachAxis(y);
    }
    // Thin margins and the legend beside the plot: the height goes to the plot
    // and its labels rather than to frames.
    chart->setMargins(QMargins(2, 2, 2, 2));
    chart->layout()->setContentsMargins(0, 0, 0, 0);
    chart->setBackgroundRoundness(0);
    chart->legend()->setAlignment(Qt::AlignRight);
    // Tick labels in the user's locale (a decimal comma in German), as every
    // other number of the window; the locale is renewed on a language change.
    chart->setLocalizeNumbers(true);
    auto* view = new QChartView(chart, this);
    view->setRenderHint(QPainter::Antialiasing);
    view->setMinimumSize(320, 200);
    return view;
}

void PlotsPanel::refresh() {
    QList<QPointF> k;
    std::array<QList<QPointF>, 3> ff, mg;
    double lo = 0, hi = 1, mlo = 0, mhi = 1, x0 = 0, x1 = 1;
    const auto& samples = history_->samples();
    if (!samples.empty()) {
        x0 = samples.front().step;
        x1 = std::max(x0 + 1, double(samples.back().step));
    }
    for (const HistorySample& h : samples) {
        k.append(QPointF(h.step, h.k));
        hi = std::max(hi, h.k);
        for (int j = 0; j < 3; ++j) {
            ff[j].append(QPointF(h.step, h.finalNewton[j]));
            mg[j].append(QPointF(h.step, h.marginDegree[j]));
            hi = std::max(hi, h.finalNewton[j]);
            mlo = std::min(mlo, h.marginDegree[j]);
            mhi = std::max(mhi, h.marginDegree[j]);
        }
    }
    // The critical finger sits on its cone's surface, at a margin of +-1e-15
    // degrees: round-off, which would otherwise stretch the axis to -10.
    if (mlo > -1e-9 * mhi) mlo = 0;
    k_->replace(k);
    for (int j = 0; j < 3; ++j) {
        final_[j]->replace(ff[j]);
        margins_[j]->replace(mg[j]);
    }
    // A line through one sample draws nothing: a single sample (the grasp at
    // rest) is shown as a point.
    const bool single = samples.size() == 1;
    if (k_->pointsVisible() != single) {
        k_->setPointsVisible(single);
        for (int j = 0; j < 3; ++j) {
            final_[j]->setPointsVisible(single);
            margins_[j]->setPointsVisible(single);
        }
    }
    // Steps are integers: ticks at whole steps, 1, 2 or 5 times a power of
    // ten apart, at most about six of them (a fixed tick count put labels
    // such as 0, 0, 0, 1 under a range of one step).
    const double raw = (x1 - x0) / 5,
                 decade = std::pow(10.0, std::floor(std::log10(std::max(raw, 1.0))));
    const double stepTick = raw <= decade       ? decade
                            : raw <= 2 * decade ? 2 * decade
                            : raw <= 5 * decade ? 5 * decade
                                                : 10 * decade;
    for (QChartView* v : {forcesView_, marginsView_}) {
        auto* x = static_cast<QValueAxis*>(v->chart()->axes(Qt::Horizontal).front());
        x->setRange(x0, x1);
        x->setTickType(QValueAxis::TicksDynamic);
        x->setTickAnchor(0);
        x->setTickInterval(stepTick);
    }
    // Round tick values on the force and margin axes.
    const std::pair<QChartView*, std::pair<double, double>> vertical[] = {
        {forcesView_, {lo, hi}}, {marginsView_, {mlo, mhi}}};
    for (const auto& [v, range] : vertical) {
        auto* y = static_cast<QValueAxis*>(v->chart()->axes(Qt::Vertical).front());
        y->setRange(range.first, range.second * 1.05);
        y->applyNiceNumbers();
    }
}

int PlotsPanel::pointCount() const { return int(k_->count()); }

bool PlotsPanel::exportPng(const QString& path, QString* error) const {
    const QImage a = forcesView_->grab().toImage(), b = marginsView_->grab().toImage();
    QImage out(std::max(a.width(), b.width()), a.height() + b.height(), QImage::Format_RGB32);
    out.fill(Qt::white);
    QPainter p(&out);
    p.drawImage(0, 0, a);
    p.drawImage(0, a.height(), b);
    p.end();
    return writeImageFile(out, path, error);
}

bool PlotsPanel::exportCsv(const QString& path, QString* error) const {
    return writeTextFile(path, history_->toCsv().toUtf8(), error);
}

}  // namespace trigrasp::widgets
