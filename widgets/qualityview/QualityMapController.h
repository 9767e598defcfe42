// The quality map in the view (docs/quality.md, "In the window"): while it
// is on, the object's surface samples are coloured by the measure the
// dragged contact would give there with the other two where they are. The
// map depends on the other two contacts only: it is computed again (on a
// worker thread, over every core, the latest contacts winning) when they,
// the measure, the friction or the object change, and the latest complete
// map is what the view shows.
#pragma once

#include <QObject>
#include <optional>

#include "qualityview/DocumentQuality.h"
#include "qualityview/LatestRunner.h"
#include "qualityview/QualityMap.h"
#include "viewport/ViewState.h"

namespace trigrasp::widgets {

class GraspDocument;

class QualityMapController : public QObject {
    Q_OBJECT
public:
    /// The map's measure until one is chosen (docs/quality.md says why).
    static constexpr quality::Measure kDefaultMeasure = quality::Measure::EpsilonLinf;

    explicit QualityMapController(GraspDocument* doc, QObject* parent = nullptr);
    ~QualityMapController() override;

    bool isEnabled() const { return enabled_; }
    quality::Measure measure() const { return measure_; }
    int finger() const { return finger_; }  ///< 0..2: the contact the map is for

    /// The map shown: its input and values (none before the first, or when off).
    const std::optional<QualityMapInput>& shownInput() const { return shownInput_; }
    const QualityMapValues& shownValues() const { return shownValues_; }
    bool computing() const { return worker_.busy(); }

public slots:
    void setEnabled(bool on);
    void setMeasure(trigrasp::quality::Measure measure);
    /// The contact being dragged (0..2): the map is for it from now on.
    void setFinger(int finger);
    /// Computes the map again if what it depends on changed.
    void refresh();

signals:
    /// A complete map is in the view (or, when off, none).
    void mapShown();
    /// A new map is being computed (the one shown stays until it is done).
    void mapPosted();

private:
    void clear();  ///< no map in the view
    void show(QualityMapInput input, QualityMapValues values, int generation);
    /// True when INPUT gives the map shown or asked for (the dragged contact aside).
    bool sameMap(const QualityMapInput& a, const QualityMapInput& b) const;

    GraspDocument* doc_;
    DocumentQuality inputs_;
    bool enabled_ = false;
    quality::Measure measure_ = kDefaultMeasure;
    int finger_ = 0;
    std::optional<QualityMapInput> posted_, shownInput_;
    QualityMapValues shownValues_;
    QualityMapItem item_;
    int generation_ = 0, shownGeneration_ = 0;
    std::unique_ptr<QualityMapComputer> computer_;  ///< used on the worker thread only
    LatestRunner worker_;                           ///< last: its thread ends first
};

}  // namespace trigrasp::widgets
