#include "panels/SolutionHistory.h"

namespace trigrasp::widgets {

SolutionHistory::SolutionHistory(std::size_t capacity, QObject* parent)
    : QObject(parent), capacity_(capacity) {}

void SolutionHistory::append(const grasp::ForceSolution& s) {
    HistorySample h;
    h.step = nextStep_++;
    h.k = s.k;
    h.feasible = s.feasible;
    for (int j = 0; j < 3; ++j) {
        h.finalNewton[j] = s.finalForce[j].norm();
        h.marginNewton[j] = s.marginsNewton[j];
        h.marginDegree[j] = s.marginsDegree[j];
    }
    samples_.push_back(h);
    while (samples_.size() > capacity_) samples_.pop_front();
    emit changed();
}

void SolutionHistory::clear() {
    samples_.clear();
    nextStep_ = 0;
    emit changed();
}

QString SolutionHistory::toCsv() const {
    QString out = QStringLiteral(
        "step,k_N,feasible,ff1_N,ff2_N,ff3_N,margin1_N,margin2_N,margin3_N,margin1_deg,margin2_deg,"
        "margin3_deg\n");
    auto num = [](double v) { return QString::number(v, 'g', 12); };
    for (const HistorySample& h : samples_) {
        out += QString::number(h.step) + ',' + num(h.k) + ',' + (h.feasible ? "1" : "0");
        for (double v : h.finalNewton) out += ',' + num(v);
        for (double v : h.marginNewton) out += ',' + num(v);
        for (double v : h.marginDegree) out += ',' + num(v);
        out += '\n';
    }
    return out;
}

}  // namespace trigrasp::widgets
