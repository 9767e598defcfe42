// Edit > Find Grasps (docs/quality.md, "In the window"): grasp synthesis
// over the object's surface samples on a worker thread, with a progress bar
// and Cancel; the best K listed with their measures; a row under the mouse
// previews its contacts in the view, a click on it applies them (the
// window records that as one undoable edit).
#pragma once

#include <QDialog>
#include <array>
#include <atomic>
#include <memory>
#include <thread>
#include <vector>

#include "grasp/GraspTypes.h"
#include "quality/Synthesis.h"
#include "qualityview/DocumentQuality.h"

class QComboBox;
class QDoubleSpinBox;
class QLabel;
class QProgressBar;
class QPushButton;
class QSpinBox;
class QTableWidget;
class QTimer;

namespace trigrasp::widgets {

class GraspDocument;

class FindGraspsDialog : public QDialog {
    Q_OBJECT
public:
    FindGraspsDialog(GraspDocument* doc, QWidget* parent = nullptr);
    ~FindGraspsDialog() override;

    QSpinBox* samplesBox() const { return samples_; }
    QSpinBox* topBox() const { return top_; }
    QComboBox* measureBox() const { return measure_; }
    QSpinBox* seedBox() const { return seed_; }
    QPushButton* searchButton() const { return search_; }
    QPushButton* cancelButton() const { return cancel_; }
    QProgressBar* progressBar() const { return progress_; }
    QTableWidget* table() const { return table_; }
    QString statusText() const;

    bool running() const { return running_; }
    /// The grasps listed, best first (after a search that was not cancelled).
    const std::vector<quality::SynthesisGrasp>& grasps() const { return grasps_; }
    bool lastCancelled() const { return cancelled_; }

public slots:
    void startSearch();
    void cancelSearch();
    /// Shows grasp ROW's contacts in the view (none for -1).
    void preview(int row);

signals:
    /// The user chose a grasp: its contacts, object frame.
    void applyRequested(const std::array<trigrasp::grasp::Contact, 3>& contacts);
    /// A search ended (finished or cancelled).
    void searchFinished();

protected:
    void changeEvent(QEvent* e) override;
    bool eventFilter(QObject* watched, QEvent* e) override;
    void done(int r) override;

private:
    void retranslate();
    void finish(quality::SynthesisResult result, QString error);
    void listGrasps();
    void stopWorker();

    GraspDocument* doc_;
    DocumentQuality inputs_;
    QSpinBox* samples_;
    QSpinBox* top_;
    QComboBox* measure_;
    QSpinBox* seed_;
    QLabel* captions_[4] = {};
    QPushButton* search_;
    QPushButton* cancel_;
    QProgressBar* progress_;
    QLabel* status_;
    QTableWidget* table_;
    QTimer* poll_;
    std::vector<quality::SynthesisGrasp> grasps_;
    quality::Measure listedMeasure_ = quality::Measure::EpsilonL1;
    bool running_ = false, cancelled_ = false;
    std::atomic<bool> cancel_flag_{false};
    std::atomic<double> fraction_{0.0};
    std::thread worker_;
};

}  // namespace trigrasp::widgets
