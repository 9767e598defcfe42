// Test helper: talks to the simulator over its pty with plain POSIX calls,
// so the hand's behaviour is observed without the host session.
#pragma once

#include <fcntl.h>
#include <poll.h>
#include <termios.h>
#include <unistd.h>

#include <QString>
#include <functional>

#include "hw/codec/FrameDecoder.h"
#include "hw/link/Clock.h"

class RawClient {
public:
    explicit RawClient(const QString& path) {
        fd_ = ::open(path.toLocal8Bit().constData(), O_RDWR | O_NOCTTY | O_NONBLOCK);
        if (fd_ < 0) return;
        termios t{};
        tcgetattr(fd_, &t);
        cfmakeraw(&t);
        tcsetattr(fd_, TCSANOW, &t);
    }
    ~RawClient() {
        if (fd_ >= 0) ::close(fd_);
    }
    bool ok() const { return fd_ >= 0; }

    void send(const trigrasp::hw::Message& m) {
        std::uint8_t buf[trigrasp::hw::kMaxWireFrame];
        const std::size_t n = trigrasp::hw::encodeFrame(m, seq_++, buf);
        if (::write(fd_, buf, n) != static_cast<ssize_t>(n)) ++writeFailures;
        lastSentUs = trigrasp::hw::monotonicUs();
    }
    void hello() {
        seq_ = 0;
        send(trigrasp::hw::makeHello(100));
    }

    /// Reads frames until pred returns true or timeoutMs passes; true when it did.
    bool readUntil(const std::function<bool(const trigrasp::hw::Message&)>& pred, int timeoutMs) {
        const qint64 end = trigrasp::hw::monotonicUs() + timeoutMs * 1000LL;
        std::uint8_t in[1024];
        while (trigrasp::hw::monotonicUs() < end) {
            pollfd p{fd_, POLLIN, 0};
            ::poll(&p, 1, 2);
            const ssize_t got = ::read(fd_, in, sizeof in);
            for (std::size_t at = 0; got > 0 && at < std::size_t(got);) {
                at += decoder_.feed(in + at, std::size_t(got) - at);
                if (decoder_.hasFrame() && pred(decoder_.frame())) return true;
            }
        }
        return false;
    }
    /// Keeps the hand fed with HEARTBEAT every periodMs for durationMs, reading along.
    void heartbeatFor(int durationMs, int periodMs,
                      const std::function<void(const trigrasp::hw::Message&)>& seen) {
        const qint64 end = trigrasp::hw::monotonicUs() + durationMs * 1000LL;
        while (trigrasp::hw::monotonicUs() < end) {
            send(trigrasp::hw::makeHeartbeat());
            readUntil(
                [&](const trigrasp::hw::Message& m) {
                    seen(m);
                    return false;
                },
                periodMs);
        }
    }
    int writeFailures = 0;
    qint64 lastSentUs = 0;

private:
    int fd_ = -1;
    std::uint16_t seq_ = 0;
    trigrasp::hw::FrameDecoder decoder_;
};
