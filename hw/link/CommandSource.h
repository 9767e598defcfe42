// What the session streams: the approach targets and, per TELEMETRY, the
// next COMMAND's targets and forces or the reason it must not be sent; and
// the grasp it takes once the fingertips have settled after the approach.
#pragma once

#include <QString>
#include <array>
#include <utility>

#include "hw/codec/Messages.h"

namespace trigrasp::hw {

enum class Withheld {
    None,        ///< send it
    Infeasible,  ///< the pipeline has no feasible solution (code says which failure)
    OverLimit,   ///< a finger's force exceeds its max_force (finger, valueN, limitN)
    NonFinite,   ///< NaN or infinite component
    Settling,    ///< the approach is done; waiting for the fingertips to come to rest
};

struct Verdict {
    Withheld reason = Withheld::None;
    int code = 0;    ///< source-specific failure code, for explain()
    int finger = 0;  ///< 1..3 when one finger is to blame
    double valueN = 0.0;
    double limitN = 0.0;
    bool operator==(const Verdict&) const = default;
};

class CommandSource {
public:
    virtual ~CommandSource() = default;

    /// Fingertip targets of the planned grasp, hand frame, metres: those of
    /// every approach, whatever grasp onSettled() took after an earlier one.
    virtual Floats9 approachTargets() const = 0;
    /// The hand's limits from HELLO_ACK, before the first compute().
    virtual void onConnected(const std::array<float, 3>& handMaxForceN) { (void)handMaxForceN; }
    /// A new approach begins (after HELLO_ACK, or stream() from holding):
    /// forget a grasp taken after an earlier one. Once per approach, outside
    /// the per-frame path: may allocate.
    virtual void onApproach() {}
    /// The approach is done and every fingertip has come to rest (t is the
    /// frame in which they did); compute() follows from this frame on. A
    /// real finger is often stopped by the object short of its target: the
    /// source may take its grasp where the fingertips are. Returns what it
    /// did, for the user ("grasp taken at ..."), or nothing. Called once per
    /// approach, outside the per-frame path: may allocate (solve, rebuild).
    virtual QString onSettled(const Telemetry& t) {
        (void)t;
        return {};
    }
    /// The session's way to onSettled(), which must not hold up its frames:
    /// beginSettle() starts taking the grasp (a source may do the work on a
    /// thread of its own), settleReady() is asked on each frame and service
    /// tick until true, meanwhile the approach targets go on with zero
    /// forces, then finishSettle() adopts the result and says what it did.
    /// The default runs onSettled() at once. A new approach (onApproach())
    /// drops a settle still under way.
    virtual void beginSettle(const Telemetry& t) { settledText_ = onSettled(t); }
    virtual bool settleReady() { return true; }
    virtual QString finishSettle() { return std::exchange(settledText_, QString()); }
    /// Fills out.tipsM and out.forcesN from one TELEMETRY. Called in the
    /// per-frame path: must not allocate or block.
    virtual Verdict compute(const Telemetry& t, Command& out) = 0;
    /// User-facing text for a withheld verdict (called only when it changes).
    virtual QString explain(const Verdict& v) const;

private:
    QString settledText_;
};

}  // namespace trigrasp::hw
