// The scene document (*.trigrasp.json, "format": "trigrasp.scene/1"):
// everything the application saves about an object and its grasp.
#pragma once

#include <Eigen/Geometry>
#include <array>
#include <optional>
#include <string>
#include <vector>

#include "grasp/GraspTypes.h"
#include "scene/SmoothNormals.h"

namespace trigrasp::scene {

struct ObjectDesc {
    std::string meshPath;    ///< as written in the file: relative to the scene file
    double unitScale = 1.0;  ///< file units to metres
    Eigen::Isometry3d worldFromObject = Eigen::Isometry3d::Identity();  ///< initial pose
    /// The pose's rotation as the file wrote it, [x, y, z, angle_rad]. Saving
    /// writes these four numbers back while worldFromObject's rotation is
    /// still exactly the one they give (the pose was not edited), so a
    /// load-save round trip changes nothing; otherwise it writes the matrix's
    /// axis-angle. Leave it alone when editing the pose.
    std::optional<Eigen::Vector4d> rotationAsWritten;
    std::optional<double> massKg;
    std::optional<double> densityKgPerM3;
    std::optional<Eigen::Vector3d> centerOfMassOverride;  ///< object frame
    /// "crease_angle_deg": smooth normals (picking, shading) keep creases
    /// sharper than this; absent: kDefaultCreaseDeg.
    std::optional<double> creaseAngleDeg;
    double creaseDeg() const { return creaseAngleDeg.value_or(kDefaultCreaseDeg); }
};

struct FingerDesc {
    double capsuleRadius = 0.008;  ///< metres
    double capsuleLength = 0.08;   ///< metres
    std::optional<double> maxForceNewton;
};

struct BoxDesc {
    Eigen::Isometry3d worldFromBox = Eigen::Isometry3d::Identity();
    std::optional<Eigen::Vector4d> rotationAsWritten;  ///< as for ObjectDesc::rotationAsWritten
    Eigen::Vector3d halfExtents = Eigen::Vector3d::Constant(0.05);
};

struct EnvironmentDesc {
    bool hasTable = true;
    double tableHeight = 0.0;  ///< world z of the table plane
    std::vector<BoxDesc> boxes;
    Eigen::Vector3d gravity{0.0, 0.0, -9.81};
};

struct CameraDesc {
    Eigen::Vector3d target = Eigen::Vector3d::Zero();
    double distance = 0.4;
    double yawDeg = 30.0;
    double pitchDeg = 25.0;
    /// Read from the scene file (or taken from the view when saving); a
    /// scene without one is framed on its object instead.
    bool given = false;
};

/// The hand that holds the object: its *.hand.json and where its base is.
struct HandRef {
    std::string filePath;  ///< as written: relative to the scene file
    Eigen::Isometry3d worldFromHand = Eigen::Isometry3d::Identity();
    std::optional<Eigen::Vector4d> rotationAsWritten;  ///< as for ObjectDesc::rotationAsWritten
};

struct Scene {
    ObjectDesc object;
    std::array<grasp::Contact, 3> contacts;  ///< object frame, inward normals
    grasp::Friction friction;
    std::array<FingerDesc, 3> fingers;
    grasp::Wrench externalWrench = grasp::Wrench::Zero();  ///< added to the weight
    EnvironmentDesc environment;
    CameraDesc camera;
    std::optional<HandRef> hand;  ///< none in scenes without a hand (and older ones)
};

}  // namespace trigrasp::scene
