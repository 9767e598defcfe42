// What the fingers must hold in teleoperation, in the hand (task) frame: the
// object's weight at its centre of mass as the object moves, plus a user
// wrench. The same convention as scene::weightWrench (hw cannot use core/scene):
// F = -m g + F_user, M = -c x (m g) + M_user, moment about the frame origin.
#pragma once

#include "grasp/GraspTypes.h"

namespace trigrasp::hw {

struct TeleopLoad {
    double massKg = 0.0;
    grasp::Vec3 centerOfMassInitial = grasp::Vec3::Zero();  ///< task frame, at the initial grasp
    grasp::Vec3 gravity{0.0, 0.0, -9.81};                   ///< task frame, m/s^2
    grasp::Wrench userWrench = grasp::Wrench::Zero();

    /// The wrench with the centre of mass moved by objectNow = R objectInitial + t.
    grasp::Wrench wrenchAt(const grasp::Mat3& rotation, const grasp::Vec3& translation) const {
        const grasp::Vec3 weight = massKg * gravity;
        const grasp::Vec3 c = rotation * centerOfMassInitial + translation;
        grasp::Wrench w;
        w.head<3>() = -weight + userWrench.head<3>();
        w.tail<3>() = -c.cross(weight) + userWrench.tail<3>();
        return w;
    }
};

}  // namespace trigrasp::hw
