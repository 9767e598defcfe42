#include "hw/sim/SimPort.h"

#include <fcntl.h>
#include <termios.h>
#include <unistd.h>

#include <cerrno>
#include <cstdio>
#include <cstdlib>
#include <cstring>

namespace trigrasp::hw::sim {
namespace {

bool makeRaw(int fd, speed_t speed) {
    termios t{};
    if (tcgetattr(fd, &t) != 0) return false;
    cfmakeraw(&t);
    t.c_cflag |= CLOCAL | CREAD;
    if (speed != 0) {
        cfsetispeed(&t, speed);
        cfsetospeed(&t, speed);
    }
    return tcsetattr(fd, TCSANOW, &t) == 0;
}

speed_t speedFor(int baud) {
    switch (baud) {
        case 9600:
            return B9600;
        case 19200:
            return B19200;
        case 38400:
            return B38400;
        case 57600:
            return B57600;
        case 115200:
            return B115200;
        case 230400:
            return B230400;
        case 460800:
            return B460800;
        case 921600:
            return B921600;
        case 1000000:
            return B1000000;
        case 2000000:
            return B2000000;
        case 3000000:
            return B3000000;
        case 4000000:
            return B4000000;
        default:
            return 0;
    }
}

}  // namespace

bool SimPort::fail(const std::string& what) {
    error_ = what + ": " + std::strerror(errno);
    close();
    return false;
}

bool SimPort::openPty(const std::string& linkPath) {
    fd_ = posix_openpt(O_RDWR | O_NOCTTY | O_NONBLOCK);
    if (fd_ < 0) return fail("posix_openpt");
    if (grantpt(fd_) != 0 || unlockpt(fd_) != 0) return fail("grantpt/unlockpt");
    const char* name = ptsname(fd_);
    if (!name) return fail("ptsname");
    path_ = name;
    slaveKeepAlive_ = ::open(name, O_RDWR | O_NOCTTY | O_NONBLOCK);
    if (slaveKeepAlive_ < 0) return fail("open " + path_);
    if (!makeRaw(slaveKeepAlive_, 0)) return fail("raw mode on " + path_);
    if (!linkPath.empty()) {
        ::unlink(linkPath.c_str());
        if (::symlink(name, linkPath.c_str()) != 0) return fail("symlink " + linkPath);
        link_ = linkPath;
    }
    return true;
}

bool SimPort::openDevice(const std::string& path, int baud) {
    const speed_t speed = speedFor(baud);
    if (speed == 0) {
        errno = EINVAL;
        return fail("baud " + std::to_string(baud) + " (expected a standard rate up to 4000000)");
    }
    fd_ = ::open(path.c_str(), O_RDWR | O_NOCTTY | O_NONBLOCK);
    if (fd_ < 0) return fail("open " + path);
    if (!makeRaw(fd_, speed)) return fail("raw mode on " + path);
    path_ = path;
    return true;
}

void SimPort::close() {
    if (!link_.empty()) ::unlink(link_.c_str());
    link_.clear();
    if (slaveKeepAlive_ >= 0) ::close(slaveKeepAlive_);
    if (fd_ >= 0) ::close(fd_);
    slaveKeepAlive_ = fd_ = -1;
}

}  // namespace trigrasp::hw::sim
