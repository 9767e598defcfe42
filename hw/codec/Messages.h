// Every message of the hand link protocol, version 1 (docs/protocol.md).
// Plain fixed-size data: decoding a frame never allocates.
#pragma once

#include <array>
#include <cstddef>
#include <cstdint>
#include <variant>

namespace trigrasp::hw {

constexpr std::uint8_t kProtocolVersion = 1;
constexpr std::size_t kMaxHandName = 234;
constexpr std::size_t kMaxErrorText = 247;

enum class MsgType : std::uint8_t {
    Hello = 0x01,
    Command = 0x02,
    Heartbeat = 0x03,
    Estop = 0x04,
    HelloAck = 0x81,
    Telemetry = 0x82,
    Ack = 0x83,
    Error = 0x8F,
};

/// Bits of Command::flags.
constexpr std::uint8_t kFlagFeasible = 0x01;
/// Bits of Telemetry::status.
constexpr std::uint8_t kStatusRelaxed = 0x01;
constexpr std::uint8_t kStatusWatchdog = 0x02;
constexpr std::uint8_t kStatusOverForce = 0x04;

using Floats9 = std::array<float, 9>;  ///< finger 1 xyz, finger 2 xyz, finger 3 xyz

struct Empty {};  ///< HEARTBEAT and ESTOP

struct Hello {
    std::uint8_t version = kProtocolVersion;
    std::uint16_t rateHz = 100;
};

struct Command {
    std::uint32_t tUs = 0;   ///< host clock
    Floats9 tipsM{};         ///< target fingertip positions, hand frame
    Floats9 forcesN{};       ///< forces the fingers apply to the object, hand frame
    std::uint8_t flags = 0;  ///< kFlagFeasible
};

struct HelloAck {
    std::uint8_t version = kProtocolVersion;
    std::uint8_t fingers = 3;
    std::array<float, 3> maxForceN{};
    std::uint8_t nameLen = 0;               ///< <= kMaxHandName
    std::array<char, kMaxHandName> name{};  ///< UTF-8, not terminated
};

struct Telemetry {
    std::uint32_t tUs = 0;    ///< hand clock
    Floats9 tipsM{};          ///< measured fingertip positions
    Floats9 forcesN{};        ///< measured forces; NaN without a sensor
    std::uint8_t status = 0;  ///< kStatus* bits
};

struct Ack {
    std::uint16_t ackedSeq = 0;
};

struct ErrorMsg {
    std::uint8_t code = 0;
    std::uint8_t textLen = 0;  ///< <= kMaxErrorText
    std::array<char, kMaxErrorText> text{};
};

using Body = std::variant<Empty, Hello, Command, HelloAck, Telemetry, Ack, ErrorMsg>;

struct Message {
    MsgType type = MsgType::Heartbeat;
    std::uint16_t seq = 0;
    Body body;
};

/// Body length of a type without its variable part; -1 for an unknown type.
int fixedBodyLength(std::uint8_t type);

/// Message constructors with the body matching the type.
Message makeHeartbeat();
Message makeEstop();
Message makeHello(std::uint16_t rateHz);
Message makeCommand(const Command& c);
Message makeTelemetry(const Telemetry& t);
Message makeAck(std::uint16_t ackedSeq);
Message makeHelloAck(const std::array<float, 3>& maxForceN, const char* name, std::size_t nameLen);
Message makeError(std::uint8_t code, const char* text, std::size_t textLen);

const char* typeName(MsgType t);

}  // namespace trigrasp::hw
