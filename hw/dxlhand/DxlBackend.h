// A DYNAMIXEL servo bus as the window's hand link backend: the hand file's
// URDF hand and servos, the hand placed where the scene puts it (else palm
// down above the contacts, as trigrasp-cli teleop does), and a DxlSession
// that holds after connecting until stream() (DxlConfig::holdUntilStream).
// See docs/dynamixel.md.
#pragma once

#include <Eigen/Geometry>
#include <memory>
#include <optional>
#include <string>
#include <vector>

#include "hand/HandFile.h"
#include "hw/dxlhand/HandServos.h"
#include "hw/dxllink/DxlSession.h"
#include "hw/link/LinkBackend.h"

namespace trigrasp::hw {

struct DxlLinkConfig {
    DxlConfig bus;         ///< port, baud, rate; the operating mode comes from the hand file
    std::string handFile;  ///< the *.hand.json, with its "servos"
    std::optional<Eigen::Isometry3d> worldFromHand;  ///< the scene's; none: palm down
};

class DxlBackend : public LinkBackend {
public:
    /// Reads the hand file. Throws hand::HandError naming the file and
    /// field: no "servos", an unknown model, no mount that reaches the grasp.
    DxlBackend(CommandSource& source, const TeleopLoop& loop, const DxlLinkConfig& config);
    ~DxlBackend() override;

    bool start() override;
    void stream() override { session_->stream(); }
    void emergencyStop() override { session_->emergencyStop(); }
    void fill(HandSnapshot& s) const override;

private:
    static SessionState stateOf(DxlState s);

    hand::LoadedHand hand_;
    std::vector<ServoChannel> servos_;
    std::unique_ptr<HandServoKinematics> kinematics_;
    std::unique_ptr<DxlSession> session_;
    DxlConfig config_;
};

}  // namespace trigrasp::hw
