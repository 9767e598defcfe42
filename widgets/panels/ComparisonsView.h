// Classroom comparisons for the current state: the paper's literal variants
// against the exact method (reduced manipulation force, the k rule for
// c2 < 0), the closed-form k against the full optimum (squeeze and time),
// and the operation counts beside the paper's Table 1.
#pragma once

#include <QElapsedTimer>
#include <QWidget>
#include <optional>

class QLabel;
class QTableWidget;

namespace trigrasp::widgets {

class GraspDocument;

class ComparisonsView : public QWidget {
    Q_OBJECT
public:
    explicit ComparisonsView(QWidget* parent = nullptr);

    QTableWidget* variants() const { return variants_; }
    QTableWidget* operations() const { return operations_; }

public slots:
    /// Recomputes at once when visible, else when next shown (the full optimum is not free).
    void showDocument(const trigrasp::widgets::GraspDocument* document);

protected:
    void showEvent(QShowEvent* e) override;
    void changeEvent(QEvent* e) override;

private:
    void retranslate();
    void fillOperationCounts();
    void compute();

    const GraspDocument* doc_ = nullptr;

    QTableWidget* variants_;
    QTableWidget* operations_;
    QLabel* variantsTitle_;
    QLabel* operationsTitle_;
    /// What the operation counts' "total" adds up and what it leaves out.
    static QString totalNote();

    /// The last timing: each measurement takes 4 ms of repeated calls, so
    /// it is taken when the view is shown and at most once a second after
    /// (a drag redraws the table every frame, and kept the view at 4 ms a frame).
    struct Timing {
        double closedUs = 0, optimumUs = 0;
        int closedRuns = 0, optimumRuns = 0;
    };
    std::optional<Timing> timing_;
    QElapsedTimer timedAt_;
};

}  // namespace trigrasp::widgets
