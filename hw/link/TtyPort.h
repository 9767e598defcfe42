// A serial port or pseudo-terminal opened by its file descriptor, for the
// link threads: raw 8N1 at any baud rate, locked against a second opener,
// non-blocking, and served through epoll so that the event loop never calls
// poll() or read() on the tty itself when it has no input.
//
// Why not QSerialPort: Linux's tty layer makes poll() and read() on a tty
// with no input pending wait for the tty's input worker (the kernel's
// tty_buffer_flush_work, run by a kworker at normal priority). Qt's event
// loop polls every notifier's descriptor at each wake-up, and QSerialPort
// reads until the tty is empty, so a real-time link thread waited as long as
// that kworker waited for a CPU (docs/protocol.md, "The window's hand link",
// measured there). Here the event loop watches an epoll descriptor instead;
// epoll asks the tty only after its input worker woke it with new bytes, a
// read asks only for what is there (another one only when the buffer came
// back full), and nothing asks whether the tty is writable: a write that does
// not go through whole keeps the rest, and only then is the tty watched for
// room.
#pragma once

#include <QObject>
#include <QString>
#include <array>
#include <cstddef>
#include <cstdint>

class QSocketNotifier;

namespace trigrasp::hw {

class TtyPort : public QObject {
    Q_OBJECT
public:
    static constexpr std::size_t kPendingCapacity =
        8192;  ///< bytes kept when the tty takes no more

    explicit TtyPort(QObject* parent = nullptr);
    ~TtyPort() override;

    /// Opens path at baud, raw 8N1, no flow control, locked for this process
    /// (flock). On failure error says why (the system's reason).
    bool open(const QString& path, int baud, QString& error);
    void close();
    bool isOpen() const { return fd_ >= 0; }
    int handle() const { return fd_; }

    /// Writes what the tty takes now and keeps the rest (up to
    /// kPendingCapacity) for when it has room. False: closed, a write error
    /// (then lost() follows), or no room for the rest (nothing kept).
    bool write(const std::uint8_t* bytes, std::size_t n);
    /// Bytes kept by write() that the tty has not taken yet.
    std::size_t bytesToWrite() const { return pendingLen_; }
    /// Bytes in the driver still to go out on the line (TIOCOUTQ; a pty reports 0).
    int driverQueued() const;
    /// Forgets what write() kept and what the driver has not sent yet.
    void clearOutput();
    /// Forgets what arrived and was not read yet.
    void clearInput();
    /// Waits up to ms for the kept bytes to go to the tty (closing only).
    bool waitForBytesWritten(int ms);
    /// Waits up to ms for input and delivers it (received()); false on timeout.
    bool waitForReadyRead(int ms);

signals:
    /// Bytes read, and when (monotonicUs()). The buffer is valid during the
    /// call only; a handler may close the port.
    void received(const std::uint8_t* data, std::size_t n, qint64 atUs);
    /// The device went away or failed; the port is closed already.
    void lost(const QString& reason);

private:
    void service();
    bool dispatch(int timeoutMs);
    void readInput();
    void writePending();
    void watchOutput(bool on);
    void fail(const QString& reason);

    int fd_ = -1;
    int epoll_ = -1;
    bool watchingOutput_ = false;
    QSocketNotifier* notifier_ = nullptr;
    std::array<std::uint8_t, 4096> rx_{};
    std::array<std::uint8_t, kPendingCapacity> pending_{};
    std::size_t pendingLen_ = 0;
};

/// Sets fd to raw 8N1 at baud (any rate the driver takes; termios2), no flow
/// control, reads returning at once. False: errno says why.
bool setRawTty(int fd, int baud);

}  // namespace trigrasp::hw
