#include "hw/link/TtyPort.h"

#include <fcntl.h>
#include <sys/epoll.h>
#include <sys/file.h>
#include <sys/ioctl.h>
#include <termios.h>
#include <unistd.h>

#include <QSocketNotifier>
#include <cerrno>
#include <cstring>

#include "hw/link/Clock.h"

namespace trigrasp::hw {
namespace {
QString systemError(int e) { return QString::fromLocal8Bit(std::strerror(e)); }
constexpr std::uint32_t kInput = EPOLLIN | EPOLLET;
}  // namespace

TtyPort::TtyPort(QObject* parent) : QObject(parent) {}

TtyPort::~TtyPort() { close(); }

bool TtyPort::open(const QString& path, int baud, QString& error) {
    close();
    const int fd =
        ::open(path.toLocal8Bit().constData(), O_RDWR | O_NOCTTY | O_NONBLOCK | O_CLOEXEC);
    if (fd < 0) {
        error = systemError(errno);
        return false;
    }
    if (::flock(fd, LOCK_EX | LOCK_NB) != 0) {
        const int e = errno;
        ::close(fd);
        error = e == EWOULDBLOCK ? tr("another program has it open (locked)") : systemError(e);
        return false;
    }
    if (!setRawTty(fd, baud)) {
        const int e = errno;
        ::close(fd);
        error = e == ENOTTY ? tr("not a serial port or terminal")
                            : tr("cannot set it to %1 baud, 8N1: %2").arg(baud).arg(systemError(e));
        return false;
    }
    ::ioctl(fd, TIOCEXCL);  // other openers refused (root excepted); the lock is what counts
    ::tcflush(fd, TCIOFLUSH);
    const int ep = ::epoll_create1(EPOLL_CLOEXEC);
    epoll_event ev{};
    ev.events = kInput;
    if (ep < 0 || ::epoll_ctl(ep, EPOLL_CTL_ADD, fd, &ev) != 0) {
        error = systemError(errno);
        if (ep >= 0) ::close(ep);
        ::close(fd);
        return false;
    }
    fd_ = fd;
    epoll_ = ep;
    pendingLen_ = 0;
    watchingOutput_ = false;
    notifier_ = new QSocketNotifier(epoll_, QSocketNotifier::Read, this);
    connect(notifier_, &QSocketNotifier::activated, this, &TtyPort::service);
    return true;
}

void TtyPort::close() {
    if (fd_ < 0) return;
    delete notifier_;
    notifier_ = nullptr;
    ::close(epoll_);
    ::close(fd_);  // releases the lock
    fd_ = epoll_ = -1;
    pendingLen_ = 0;
}

void TtyPort::fail(const QString& reason) {
    close();
    emit lost(reason);
}

void TtyPort::service() { dispatch(0); }

bool TtyPort::dispatch(int timeoutMs) {
    epoll_event ev{};
    const int n = ::epoll_wait(epoll_, &ev, 1, timeoutMs);
    if (n <= 0) return false;
    if (ev.events & EPOLLIN) readInput();
    if (fd_ < 0) return true;
    if (ev.events & (EPOLLHUP | EPOLLERR)) {
        fail(tr("the device hung up"));
        return true;
    }
    if (ev.events & EPOLLOUT) writePending();
    return true;
}

void TtyPort::readInput() {
    // Edge-triggered: everything there is read now. A read shorter than the
    // buffer took all the tty had; reading again would make it wait for its
    // input worker.
    for (;;) {
        const qint64 atUs = monotonicUs();
        const ssize_t got = ::read(fd_, rx_.data(), rx_.size());
        if (got < 0) {
            if (errno == EAGAIN || errno == EINTR) return;
            fail(systemError(errno));
            return;
        }
        if (got == 0) {
            fail(tr("the device hung up"));
            return;
        }
        emit received(rx_.data(), std::size_t(got), atUs);
        if (fd_ < 0 || std::size_t(got) < rx_.size()) return;
    }
}

bool TtyPort::write(const std::uint8_t* bytes, std::size_t n) {
    if (fd_ < 0) return false;
    std::size_t done = 0;
    if (pendingLen_ == 0) {
        const ssize_t w = ::write(fd_, bytes, n);
        if (w < 0 && errno != EAGAIN && errno != EINTR) {
            fail(systemError(errno));
            return false;
        }
        done = w > 0 ? std::size_t(w) : 0;
        if (done == n) return true;
    }
    if (pendingLen_ + (n - done) > pending_.size()) return false;
    std::memcpy(pending_.data() + pendingLen_, bytes + done, n - done);
    pendingLen_ += n - done;
    watchOutput(true);
    return true;
}

void TtyPort::writePending() {
    if (pendingLen_ == 0) {
        watchOutput(false);
        return;
    }
    const ssize_t w = ::write(fd_, pending_.data(), pendingLen_);
    if (w < 0) {
        if (errno == EAGAIN || errno == EINTR) return;
        fail(systemError(errno));
        return;
    }
    std::memmove(pending_.data(), pending_.data() + w, pendingLen_ - std::size_t(w));
    pendingLen_ -= std::size_t(w);
    if (pendingLen_ == 0) watchOutput(false);
}

void TtyPort::watchOutput(bool on) {
    // Only while bytes wait: each wake-up for room also asks the tty for input.
    if (on == watchingOutput_ || fd_ < 0) return;
    epoll_event ev{};
    ev.events = kInput | (on ? EPOLLOUT : 0u);
    ::epoll_ctl(epoll_, EPOLL_CTL_MOD, fd_, &ev);
    watchingOutput_ = on;
}

int TtyPort::driverQueued() const {
    int queued = 0;
    if (fd_ < 0 || ::ioctl(fd_, TIOCOUTQ, &queued) != 0) return 0;
    return queued;
}

void TtyPort::clearOutput() {
    pendingLen_ = 0;
    watchOutput(false);
    if (fd_ >= 0) ::tcflush(fd_, TCOFLUSH);
}

void TtyPort::clearInput() {
    if (fd_ >= 0) ::tcflush(fd_, TCIFLUSH);
}

bool TtyPort::waitForBytesWritten(int ms) {
    const qint64 end = monotonicUs() + qint64(ms) * 1000;
    while (fd_ >= 0 && pendingLen_ > 0) {
        const qint64 left = (end - monotonicUs()) / 1000;
        if (left <= 0) return false;
        dispatch(int(left));
    }
    return pendingLen_ == 0;
}

bool TtyPort::waitForReadyRead(int ms) { return fd_ >= 0 && dispatch(ms); }

}  // namespace trigrasp::hw
