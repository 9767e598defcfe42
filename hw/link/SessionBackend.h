// The TriGrasp protocol's Session as a link backend (docs/protocol.md).
#pragma once

#include "hw/link/LinkBackend.h"
#include "hw/link/Session.h"

namespace trigrasp::hw {

class SessionBackend : public LinkBackend {
public:
    SessionBackend(CommandSource& source, const SessionConfig& config);

    bool start() override;
    void stream() override { session_.stream(); }
    void emergencyStop() override { session_.emergencyStop(); }
    void fill(HandSnapshot& s) const override;

private:
    Session session_;
    SessionConfig config_;
};

}  // namespace trigrasp::hw
