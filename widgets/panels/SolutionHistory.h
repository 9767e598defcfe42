// The solutions seen while the user drags: one sample per solution change,
// for the plots and the history CSV. Bounded, oldest dropped first.
#pragma once

#include <QObject>
#include <QString>
#include <array>
#include <deque>

#include "grasp/GraspTypes.h"

namespace trigrasp::widgets {

struct HistorySample {
    int step = 0;
    double k = 0.0;
    bool feasible = false;
    std::array<double, 3> finalNewton{};
    std::array<double, 3> marginNewton{};
    std::array<double, 3> marginDegree{};
};

class SolutionHistory : public QObject {
    Q_OBJECT
public:
    explicit SolutionHistory(std::size_t capacity = 5000, QObject* parent = nullptr);

    void append(const grasp::ForceSolution& s);
    void clear();
    const std::deque<HistorySample>& samples() const { return samples_; }
    /// C locale, header line first.
    QString toCsv() const;

signals:
    void changed();

private:
    std::size_t capacity_;
    int nextStep_ = 0;
    std::deque<HistorySample> samples_;
};

}  // namespace trigrasp::widgets
