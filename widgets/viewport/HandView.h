// What the renderer draws of the scene's hand in one frame: its links'
// visual elements at their forward-kinematics poses, the joints over their
// torque limit and, per finger, whether its tip reached the contact. Fixed
// capacity, filled by the document (document/HandTrack.h) on every frame.
#pragma once

#include <QMatrix4x4>
#include <QVector3D>
#include <QVector4D>
#include <array>
#include <memory>
#include <vector>

#include "scene/Mesh.h"

namespace trigrasp::widgets {

/// One visual element of a link.
struct HandPart {
    enum class Shape { Box, Cylinder, Sphere, Mesh };
    Shape shape = Shape::Box;
    /// The unit primitive (the renderer's box of half extents 1, cylinder of
    /// radius 1 from z = 0 to 1, sphere of radius 1) or the mesh, to the world.
    QMatrix4x4 worldFromPart;
    QVector4D color{0.7f, 0.7f, 0.7f, 1.0f};
    int mesh = -1;    ///< index into HandView::meshes for a Mesh
    int finger = -1;  ///< 0..2: the finger the link belongs to; -1 the palm
    bool colliding = false;
};

struct HandJointMark {
    QVector3D position;  ///< world
    QVector3D axis;      ///< world, unit
    bool overLimit = false;
};

struct HandFingerMark {
    bool reached = true;
    QVector3D tip;     ///< the tip centre drawn (world)
    QVector3D target;  ///< where it should be: the contact's tip centre
};

struct HandView {
    static constexpr int kMaxParts = 96;
    static constexpr int kMaxJoints = 48;
    bool shown = false;  ///< a hand is loaded and the view shows it
    /// The link meshes, shared with the document; replaced only when another hand is loaded.
    std::shared_ptr<const std::vector<scene::MeshPtr>> meshes;
    std::array<HandPart, kMaxParts> parts{};
    int partCount = 0;
    std::array<HandJointMark, kMaxJoints> joints{};
    int jointCount = 0;
    std::array<HandFingerMark, 3> fingers{};
    float markRadius = 0.006f;  ///< m: the joint marks' size
};

}  // namespace trigrasp::widgets
