#include "panels/HandReport.h"

#include <QJsonArray>
#include <cmath>

#include "document/HandTrack.h"

namespace trigrasp::widgets {
namespace {

QJsonValue finiteOrNull(double v) { return std::isfinite(v) ? QJsonValue(v) : QJsonValue(); }

QJsonArray vec(const Eigen::Vector3d& v) { return {v.x(), v.y(), v.z()}; }

}  // namespace

QJsonObject handToJson(const HandTrack& h) {
    const hand::HandModel& m = h.model();
    QJsonArray joints;
    for (int q = 0; q < m.dof(); ++q) {
        const hand::Joint& j = m.movingJoint(q);
        joints.append(
            QJsonObject{{"name", QString::fromStdString(j.name)},
                        {"finger", j.finger >= 0 ? QJsonValue(j.finger + 1) : QJsonValue()},
                        {"type", QString::fromLatin1(hand::jointTypeName(j.type))},
                        {"q", h.frame().q[q]},
                        {"lower", finiteOrNull(j.lower)},
                        {"upper", finiteOrNull(j.upper)},
                        {"torque", h.frame().torque[q]},
                        {"effort_limit", j.effortLimit ? QJsonValue(*j.effortLimit) : QJsonValue()},
                        {"load", finiteOrNull(h.torqueRatio(q))},
                        {"over_limit", h.overLimit(q)}});
    }
    QJsonArray fingers;
    for (int i = 0; i < 3; ++i)
        fingers.append(QJsonObject{{"tip_link", QString::fromStdString(m.finger(i).tipLink)},
                                   {"reached", h.fingerReached(i)},
                                   {"distance", h.frame().fingers[i].distance},
                                   {"tip_centre", vec(h.frame().fingers[i].tipCentre)},
                                   {"target", vec(h.targets()[i])}});
    return {{"robot", QString::fromStdString(m.robotName())},
            {"torque_convention",
             "tau = J^T ff: ff the force each fingertip applies on the object (world frame, N), "
             "tau the torque the joint's motor applies, positive about its URDF axis"},
            {"joints", joints},
            {"fingers", fingers}};
}

}  // namespace trigrasp::widgets
