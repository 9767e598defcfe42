#include "hw/codec/Messages.h"

#include <algorithm>

namespace trigrasp::hw {

int fixedBodyLength(std::uint8_t type) {
    switch (static_cast<MsgType>(type)) {
        case MsgType::Hello:
            return 3;
        case MsgType::Command:
            return 77;
        case MsgType::Heartbeat:
            return 0;
        case MsgType::Estop:
            return 0;
        case MsgType::HelloAck:
            return 15;
        case MsgType::Telemetry:
            return 77;
        case MsgType::Ack:
            return 2;
        case MsgType::Error:
            return 2;
    }
    return -1;
}

Message makeHeartbeat() { return Message{MsgType::Heartbeat, 0, Empty{}}; }
Message makeEstop() { return Message{MsgType::Estop, 0, Empty{}}; }
Message makeHello(std::uint16_t rateHz) {
    return Message{MsgType::Hello, 0, Hello{kProtocolVersion, rateHz}};
}
Message makeCommand(const Command& c) { return Message{MsgType::Command, 0, c}; }
Message makeTelemetry(const Telemetry& t) { return Message{MsgType::Telemetry, 0, t}; }
Message makeAck(std::uint16_t ackedSeq) { return Message{MsgType::Ack, 0, Ack{ackedSeq}}; }

Message makeHelloAck(const std::array<float, 3>& maxForceN, const char* name, std::size_t nameLen) {
    HelloAck a;
    a.maxForceN = maxForceN;
    a.nameLen = static_cast<std::uint8_t>(std::min(nameLen, kMaxHandName));
    std::copy_n(name, a.nameLen, a.name.begin());
    return Message{MsgType::HelloAck, 0, a};
}

Message makeError(std::uint8_t code, const char* text, std::size_t textLen) {
    ErrorMsg e;
    e.code = code;
    e.textLen = static_cast<std::uint8_t>(std::min(textLen, kMaxErrorText));
    std::copy_n(text, e.textLen, e.text.begin());
    return Message{MsgType::Error, 0, e};
}

const char* typeName(MsgType t) {
    switch (t) {
        case MsgType::Hello:
            return "HELLO";
        case MsgType::Command:
            return "COMMAND";
        case MsgType::Heartbeat:
            return "HEARTBEAT";
        case MsgType::Estop:
            return "ESTOP";
        case MsgType::HelloAck:
            return "HELLO_ACK";
        case MsgType::Telemetry:
            return "TELEMETRY";
        case MsgType::Ack:
            return "ACK";
        case MsgType::Error:
            return "ERROR";
    }
    return "unknown";
}

}  // namespace trigrasp::hw
