#include "panels/HandStep.h"

#include <QCoreApplication>
#include <cmath>

#include "document/HandTrack.h"
#include "panels/Format.h"

namespace trigrasp::widgets {
namespace {

class HandStepText {
    Q_DECLARE_TR_FUNCTIONS(PipelineSteps)
public:
    static PipelineStep make(const HandTrack& h, const grasp::ForceSolution& s) {
        const hand::HandModel& m = h.model();
        QStringList inputs;
        for (int i = 0; i < 3; ++i) {
            //: %1 a finger (1..3); %2 its final force ff (N); %3 its tip centre's Jacobian
            inputs << tr("finger %1: ff = %2 N, J =\n%3")
                          .arg(i + 1)
                          .arg(formatVector(s.finalForce[i], 3),
                               formatMatrix(h.frame().fingers[i].jacobian, 4));
            if (!h.fingerReached(i))
                //: %1 a finger, %2 how far its tip stays from the contact, mm
                inputs << tr("finger %1 is out of reach (%2 mm short): J is at its nearest reach")
                              .arg(i + 1)
                              .arg(formatNumber(h.frame().fingers[i].distance * 1e3, 1));
        }
        QStringList numbers;
        for (int q = 0; q < m.dof(); ++q) {
            const hand::Joint& j = m.movingJoint(q);
            const QString unit =
                j.type == hand::JointType::Prismatic ? QStringLiteral("N") : QStringLiteral("N·m");
            const QString tau = QStringLiteral("%1: \u03c4 = %2 %3")
                                    .arg(QString::fromStdString(j.name),
                                         formatNumber(h.frame().torque[q], 3), unit);
            const double ratio = h.torqueRatio(q);
            numbers << (std::isfinite(ratio)
                            //: %1 the torque, %2 its limit, %3 the unit, %4 the ratio in percent
                            ? tr("%1 of %2 %3 (%4 %)")
                                      .arg(tau, formatNumber(*j.effortLimit, 2), unit,
                                           formatNumber(ratio * 100, 0)) +
                                  (h.overLimit(q) ? tr(": over its limit") : QString())
                            : tau);
        }
        ViewOptions show;
        show.cones = show.manipulationForces = show.internalForces = show.basis = show.screwAxis =
            false;
        show.finalForces = show.hand = true;
        return {tr("8. Joint torques"), tr("virtual work"),
                //: tau: the joints' torques, J: a fingertip's Jacobian, ff: its final force
                tr("\u03c4 = J\u1d40 ff: \u03c4 \u00b7 dq = ff \u00b7 (J dq) for every small "
                   "motion dq of the joints"),
                inputs, numbers, show};
    }
};

}  // namespace

PipelineStep jointTorqueStep(const HandTrack& hand, const grasp::ForceSolution& solution) {
    return HandStepText::make(hand, solution);
}

}  // namespace trigrasp::widgets
