#include "hw/link/SerialLink.h"

#include <poll.h>
#include <sys/ioctl.h>

#include <QFileInfo>
#include <cerrno>

#include "hw/link/Clock.h"

namespace trigrasp::hw {

SerialLink::SerialLink(QObject* parent) : QObject(parent) {
    connect(&port_, &QSerialPort::readyRead, this, &SerialLink::onReadyRead);
    connect(&port_, &QSerialPort::errorOccurred, this, &SerialLink::onError);
}

SerialLink::~SerialLink() { close(); }

QString SerialLink::devicePath(const QString& port) {
    if (port.startsWith(QLatin1Char('/'))) return port;
    // A path with a directory in it, or a file here, is relative to the
    // working directory; a bare name (ttyUSB0) is a device in /dev/ as
    // QSerialPort reads it.
    const QFileInfo here(port);
    if (port.contains(QLatin1Char('/')) || here.exists()) return here.absoluteFilePath();
    return QStringLiteral("/dev/") + port;
}

bool SerialLink::open(const QString& port, int baud, QString& error) {
    close();
    const QString path = devicePath(port);
    port_.setPortName(path);
    if (!port_.open(QIODevice::ReadWrite)) {
        error = path == port
                    ? tr("cannot open %1: %2").arg(port, port_.errorString())
                    //: %1 the port as given, %2 the path opened for it.
                    : tr("cannot open %1 (as %2): %3").arg(port, path, port_.errorString());
        return false;
    }
    const bool configured = port_.setBaudRate(baud) && port_.setDataBits(QSerialPort::Data8) &&
                            port_.setParity(QSerialPort::NoParity) &&
                            port_.setStopBits(QSerialPort::OneStop) &&
                            port_.setFlowControl(QSerialPort::NoFlowControl);
    if (!configured) {
        error = tr("cannot set %1 to %2 baud 8N1: %3").arg(port).arg(baud).arg(port_.errorString());
        port_.close();
        return false;
    }
    portName_ = port;
    baud_ = baud;
    port_.clear();
    // Whatever the hand's decoder holds from before (a frame cut off when the
    // port went away) ends here, not in our first frame.
    needDelimiter_ = true;
    lastSendUs_ = 0;  // the time the port was away is no gap between two frames on it
    return true;
}

void SerialLink::close() {
    if (port_.isOpen()) port_.close();
}

bool SerialLink::osWritable() const {
    pollfd p{static_cast<int>(port_.handle()), POLLOUT, 0};
    return ::poll(&p, 1, 0) == 1 && (p.revents & POLLOUT);
}

bool SerialLink::draining() const {
    if (port_.bytesToWrite() > 0 || !osWritable()) return false;
    int osQueued = 0;  // bytes in the driver still to go out (a pty reports 0)
    if (::ioctl(static_cast<int>(port_.handle()), TIOCOUTQ, &osQueued) != 0) osQueued = 0;
    return osQueued <= static_cast<int>(kStreamWireBytes);
}

int SerialLink::send(const Message& m) {
    if (!port_.isOpen()) return kClosed;
    if (m.type == MsgType::Estop) {
        // A backlog (in Qt or the driver) must not delay the stop: discard
        // it; a frame cut off by this ends at the delimiter in front of the
        // ESTOP. A line that drains holds at most the frame on its way out.
        if (!draining()) {
            port_.clear(QSerialPort::Output);
            needDelimiter_ = true;
        }
    } else if (!draining()) {
        ++skipped_;
        return kNotDraining;
    }
    std::uint8_t buf[1 + kMaxWireFrame];
    buf[0] = 0x00;  // the delimiter, sent only when needed
    const std::size_t lead = needDelimiter_ ? 1 : 0;
    const std::uint16_t seq = txSeq_.take();
    const std::size_t n = lead + encodeFrame(m, seq, buf + 1);
    if (port_.write(reinterpret_cast<const char*>(buf + 1 - lead), static_cast<qint64>(n)) !=
        static_cast<qint64>(n))
        return kClosed;
    needDelimiter_ = false;
    // Hand the bytes to the OS now when it takes them (a full OS buffer
    // would fail the write with EAGAIN); otherwise the write notifier does.
    if (osWritable()) port_.flush();
    ++framesSent_;
    const std::int64_t now = monotonicUs();
    if (lastSendUs_ != 0) sendGaps_.add(static_cast<std::uint64_t>(now - lastSendUs_));
    lastSendUs_ = now;
    return seq;
}

void SerialLink::flush(int ms) {
    if (port_.isOpen() && port_.bytesToWrite() > 0) port_.waitForBytesWritten(ms);
}

void SerialLink::onReadyRead() {
    const qint64 atUs = monotonicUs();
    for (;;) {
        const qint64 got =
            port_.read(reinterpret_cast<char*>(rx_.data()), static_cast<qint64>(rx_.size()));
        if (got <= 0) break;
        const std::uint8_t* p = rx_.data();
        std::size_t left = static_cast<std::size_t>(got);
        while (left > 0) {
            const std::size_t used = decoder_.feed(p, left);
            p += used;
            left -= used;
            if (!decoder_.hasFrame()) continue;
            // The hand counts its frames from 0 again at each HELLO_ACK.
            if (decoder_.frame().type == MsgType::HelloAck) rxSeq_.reset();
            rxSeq_.observe(decoder_.frame().seq);
            emit frameReceived(decoder_.frame(), atUs);
            if (!port_.isOpen()) return;  // a handler closed the link
        }
    }
}

void SerialLink::onError(QSerialPort::SerialPortError e) {
    if (e == QSerialPort::NoError || e == QSerialPort::TimeoutError) return;
    if ((e == QSerialPort::ResourceError || e == QSerialPort::WriteError) &&
        (errno == EAGAIN || errno == EWOULDBLOCK)) {
        // The OS buffer is full: the line is slow, not gone. The bytes stay
        // queued and go when it drains.
        port_.clearError();
        return;
    }
    const QString reason = port_.errorString();
    if (e == QSerialPort::OpenError || e == QSerialPort::DeviceNotFoundError ||
        e == QSerialPort::PermissionError)
        return;  // reported by open()
    close();
    emit deviceLost(reason);
}

}  // namespace trigrasp::hw
