// A pseudo-terminal pair for the link benchmarks: the host side writes into
// the slave (raw mode, non-blocking), the bytes are drained from the master
// now and then so that the writes never block.
#pragma once

#include <fcntl.h>
#include <termios.h>
#include <unistd.h>

#include <cstdint>
#include <cstdlib>

struct BenchPty {
    int master = -1, slave = -1;
    BenchPty() {
        master = posix_openpt(O_RDWR | O_NOCTTY | O_NONBLOCK);
        grantpt(master);
        unlockpt(master);
        slave = ::open(ptsname(master), O_RDWR | O_NOCTTY | O_NONBLOCK);
        termios t{};
        tcgetattr(slave, &t);
        cfmakeraw(&t);
        tcsetattr(slave, TCSANOW, &t);
    }
    ~BenchPty() {
        ::close(slave);
        ::close(master);
    }
    BenchPty(const BenchPty&) = delete;
    BenchPty& operator=(const BenchPty&) = delete;
    void drain() {
        std::uint8_t sink[4096];
        while (::read(master, sink, sizeof sink) > 0) {
        }
    }
};
