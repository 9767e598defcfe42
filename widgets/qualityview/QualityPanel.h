// The Quality panel (docs/quality.md, "In the window"): every grasp-quality
// measure of the current contacts, computed off the GUI thread while the
// contacts are dragged (latest wins: a drag step never waits for it), the
// characteristic length the torques are divided by, force closure; and the
// robust versions on demand, over N samples of friction and contact
// position with the seed given. The numbers are trigrasp-cli quality's.
#pragma once

#include <QWidget>
#include <map>
#include <memory>
#include <optional>

#include "quality/Measure.h"
#include "qualityview/DocumentQuality.h"
#include "qualityview/LatestRunner.h"

class QComboBox;
class QDoubleSpinBox;
class QFormLayout;
class QLabel;
class QPushButton;
class QSpinBox;

namespace trigrasp::widgets {

class GraspDocument;

class QualityPanel : public QWidget {
    Q_OBJECT
public:
    explicit QualityPanel(QWidget* parent = nullptr);
    ~QualityPanel() override;

    /// Follows DOC's contacts from now on (not owned).
    void setDocument(GraspDocument* doc);

    /// The text shown for KEY (trigrasp-cli quality's JSON keys:
    /// "epsilon_l1", ..., "force_closure", "characteristic_length", "mu";
    /// and "force_closure_probability", "mean", "quantile_05" for the robust ones).
    QString valueText(const QString& key) const;
    /// The reading shown (ok false before the first, or when there is none).
    const QualityReading& reading() const { return reading_; }
    /// A computation is under way (measures or robust).
    bool computing() const;
    QString statusText() const;

    QSpinBox* edgesBox() const { return edges_; }
    QComboBox* robustMeasureBox() const { return robustMeasure_; }
    QSpinBox* robustSamplesBox() const { return robustSamples_; }
    QDoubleSpinBox* robustDmuBox() const { return robustDmu_; }
    QDoubleSpinBox* robustDposBox() const { return robustDposMm_; }  ///< millimetres
    QSpinBox* robustSeedBox() const { return robustSeed_; }
    QPushButton* robustButton() const { return robustButton_; }

public slots:
    /// Measures the current contacts again (on the worker; shown when done).
    void refresh();
    /// The robust versions with the fields' N, dmu, delta and seed.
    void computeRobust();

signals:
    /// A reading was shown (after a refresh).
    void readingShown();
    /// The robust versions were shown (or why not).
    void robustShown();

protected:
    void changeEvent(QEvent* e) override;
    void showEvent(QShowEvent* e) override;

private:
    void retranslate();
    QLabel* addRow(QFormLayout* form, const char* key);
    void setRow(const char* key, const QString& text);
    void show(const QualityReading& r, int generation);

    GraspDocument* doc_ = nullptr;
    DocumentQuality inputs_;
    QualityReading reading_;
    std::map<QString, QLabel*> values_, captions_;
    QLabel* status_ = nullptr;
    QLabel* robustStatus_ = nullptr;
    QLabel* robustTitle_ = nullptr;
    QSpinBox* edges_ = nullptr;
    QComboBox* robustMeasure_ = nullptr;
    QSpinBox* robustSamples_ = nullptr;
    QDoubleSpinBox* robustDmu_ = nullptr;
    QDoubleSpinBox* robustDposMm_ = nullptr;
    QSpinBox* robustSeed_ = nullptr;
    QPushButton* robustButton_ = nullptr;
    QLabel* robustCaptions_[5] = {};
    int posted_ = 0, shown_ = 0;  ///< generations of the readings asked for and shown
    bool robustRunning_ = false;
    // Last: their threads end before the panel's members go.
    LatestRunner worker_, robustWorker_;
};

}  // namespace trigrasp::widgets
