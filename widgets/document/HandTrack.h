// The scene's hand in the open document: the hand file and its URDF, its
// link meshes, and its state in the current frame. Each frame (follow) the
// three tip centres go to the contacts as the object stands (IK warm-started
// from the last frame), with their Jacobians and the joint torques
// tau = J^T ff for the final forces, the links' poses and their collisions
// with the object and the table; all of it allocation-free once loaded.
#pragma once

#include <Eigen/Geometry>
#include <array>
#include <memory>
#include <string>
#include <vector>

#include "grasp/GraspTypes.h"
#include "hand/HandFile.h"
#include "hand/HandFrame.h"
#include "scene/LinkCollision.h"
#include "scene/Scene.h"
#include "viewport/HandView.h"

namespace trigrasp::widgets {

class HandTrack {
public:
    /// Reads the hand file, its URDF and its link meshes. Throws
    /// std::exception (hand::HandError, scene::MeshLoadError) naming the file.
    explicit HandTrack(const std::string& handPath);
    ~HandTrack();

    const hand::HandModel& model() const { return hand_.model; }
    /// The hand file, as it was opened.
    const std::string& path() const { return path_; }
    const hand::HandFile& file() const { return hand_.file; }
    const hand::HandFrame& frame() const { return frame_; }
    /// World pose of every link (HandModel::linkNames order) in this frame.
    const std::vector<Eigen::Isometry3d>& linkPoses() const { return linkPoses_; }
    const std::string& linkName(int link) const { return linkNames_[std::size_t(link)]; }
    /// 0..2: the finger whose chain holds the link; -1 for the palm.
    int linkFinger(int link) const { return linkFinger_[std::size_t(link)]; }
    const hand::Points& targets() const { return targets_; }
    const Eigen::Isometry3d& worldFromHand() const { return worldFromHand_; }

    /// The object and its surroundings the links are checked against; null
    /// for none (no collisions are reported then).
    void setWorld(scene::BulletMeshPtr object, const scene::EnvironmentDesc& environment);

    /// One frame: the base at WORLDFROMHAND, each finger's tip centre to
    /// contact - radius * inward normal as the object stands, warm-started
    /// from the last frame; torques for the solution's final forces (zero
    /// without a solution or forces that are not finite); link poses and
    /// collisions. Allocates nothing.
    void follow(const scene::Scene& scene, const Eigen::Isometry3d& worldFromHand,
                const Eigen::Isometry3d& worldFromObject, const grasp::ForceSolution* solution);
    /// The next follow starts from the neutral pose (and the IK's spread
    /// starts), not from the last frame: after a jump (another scene, an undo).
    void restart();

    /// The final forces the torques are for (zero when there were none).
    const hand::Forces& forces() const { return forces_; }
    /// |tau| / limit of the joint driving q[qIndex]; NaN when it has no limit.
    double torqueRatio(int qIndex) const;
    bool overLimit(int qIndex) const { return torqueRatio(qIndex) > 1.0; }
    bool fingerReached(int finger) const { return frame_.fingers[finger].reached; }
    /// Links against the object, the table and the boxes in this frame.
    const std::vector<scene::CollisionPair>& collisions() const { return *collisions_; }

    /// The hand's part of the view: link visuals, joint marks, reach marks.
    void fillView(HandView& out) const;

private:
    std::string path_;
    hand::LoadedHand hand_;
    hand::HandFrame frame_;
    hand::Forces forces_{};
    Eigen::Isometry3d worldFromHand_ = Eigen::Isometry3d::Identity();
    std::vector<std::string> linkNames_;
    std::vector<int> linkFinger_;  ///< per link: 0..2, -1 the palm
    std::vector<Eigen::Isometry3d> linkPoses_;
    std::vector<scene::LinkShape> shapes_;  ///< collision elements
    std::shared_ptr<const std::vector<scene::MeshPtr>> meshes_;
    std::vector<int> visualMesh_;  ///< per visual: index into meshes_, -1 for a primitive
    std::vector<int> visualLink_;  ///< per visual: its link
    std::vector<int> jointLink_;   ///< per q index: the joint's child link
    hand::Points targets_{};       ///< this frame's tip-centre targets (world)
    std::array<int, 3> tipLink_{};
    std::unique_ptr<scene::LinkCollisions> world_;
    const std::vector<scene::CollisionPair>* collisions_ = &none_;
    std::vector<scene::CollisionPair> none_;
    bool fresh_ = true;  ///< the next follow starts from the neutral pose
};

}  // namespace trigrasp::widgets
