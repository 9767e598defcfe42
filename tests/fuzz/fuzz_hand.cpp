// libFuzzer target: any byte string through the URDF reader (three tip links
// named tip1, tip2, tip3; meshes looked up beside the bundled hand) and
// through the *.hand.json reader. Every input either loads or is refused with
// one HandError whose message is one line starting with the source's name; a
// hand that loads takes forward kinematics, a Jacobian and a short IK without
// crashing. Nothing else may escape, crash or hang.
#include <cstdint>
#include <cstdlib>
#include <string>

#include "hand/HandFile.h"
#include "hand/HandIk.h"

using namespace trigrasp;

namespace {

void checkMessage(const hand::HandError& e, const std::string& source) {
    const std::string m = e.what();
    if (m.rfind(source + ": ", 0) != 0 || m.find('\n') != std::string::npos) std::abort();
}

void exercise(const hand::HandModel& m) {
    hand::JointVector q = m.neutralPose();
    hand::IkOptions options;
    options.maxIterations = 8;
    options.starts = 2;
    for (int f = 0; f < 3; ++f) {
        Eigen::Vector3d tip;
        hand::FingerJacobian j;
        m.tipJacobian(f, q, Eigen::Isometry3d::Identity(), tip, j);
        hand::reachFinger(m, f, tip + Eigen::Vector3d(0.01, 0, 0), Eigen::Isometry3d::Identity(), q,
                          options);
    }
}

}  // namespace

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
    const std::string text(reinterpret_cast<const char*>(data), size);
    try {
        const hand::HandModel m = hand::HandModel::fromUrdfText(
            text, "fuzz.urdf", TRIGRASP_SOURCE_DIR "/assets/hands",
            {hand::FingerSpec{"tip1", 0.0}, hand::FingerSpec{"tip2", 0.0},
             hand::FingerSpec{"tip3", 0.0}});
        exercise(m);
    } catch (const hand::HandError& e) {
        checkMessage(e, "fuzz.urdf");
    }
    try {
        hand::parseHandFile(text, "fuzz.hand.json", TRIGRASP_SOURCE_DIR "/assets/hands");
    } catch (const hand::HandError& e) {
        checkMessage(e, "fuzz.hand.json");
    }
    return 0;
}
