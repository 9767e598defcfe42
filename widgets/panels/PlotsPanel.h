// Qt Charts of the drag history: k and the final-force magnitudes, and the
// per-finger cone margins; exported as PNG (the charts) or CSV (the samples).
#pragma once

#include <QWidget>
#include <array>

class QChart;
class QChartView;
class QLineSeries;

namespace trigrasp::widgets {

class SolutionHistory;

class PlotsPanel : public QWidget {
    Q_OBJECT
public:
    explicit PlotsPanel(SolutionHistory* history, QWidget* parent = nullptr);

    bool exportPng(const QString& path, QString* error) const;
    bool exportCsv(const QString& path, QString* error) const;
    int pointCount() const;  ///< points in the k series

public slots:
    void refresh();

protected:
    void changeEvent(QEvent* e) override;

private:
    QChartView* makeView(QChart* chart);
    void retranslate();

    SolutionHistory* history_;
    QLineSeries* k_;
    std::array<QLineSeries*, 3> final_{};
    std::array<QLineSeries*, 3> margins_{};
    QChartView* forcesView_;
    QChartView* marginsView_;
};

}  // namespace trigrasp::widgets
