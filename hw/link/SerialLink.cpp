#include "hw/link/SerialLink.h"

#include <QFileInfo>

#include "hw/link/Clock.h"

namespace trigrasp::hw {

SerialLink::SerialLink(QObject* parent) : QObject(parent) {
    connect(&port_, &TtyPort::received, this, &SerialLink::onReceived);
    connect(&port_, &TtyPort::lost, this, &SerialLink::onLost);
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
    QString why;
    if (!port_.open(path, baud, why)) {
        error = path == port ? tr("cannot open %1: %2").arg(port, why)
                             //: %1 the port as given, %2 the path opened for it.
                             : tr("cannot open %1 (as %2): %3").arg(port, path, why);
        return false;
    }
    portName_ = port;
    baud_ = baud;
    // Whatever the hand's decoder holds from before (a frame cut off when the
    // port went away) ends here, not in our first frame.
    needDelimiter_ = true;
    lastSendUs_ = 0;  // the time the port was away is no gap between two frames on it
    return true;
}

void SerialLink::close() {
    if (port_.isOpen()) port_.close();
}

bool SerialLink::draining() const {
    // Nothing kept back by the port, and at most one frame in the driver (a pty reports 0).
    return port_.bytesToWrite() == 0 && port_.driverQueued() <= static_cast<int>(kStreamWireBytes);
}

int SerialLink::send(const Message& m) {
    if (!port_.isOpen()) return kClosed;
    if (m.type == MsgType::Estop) {
        // A backlog (kept by the port or in the driver) must not delay the stop: discard
        // it; a frame cut off by this ends at the delimiter in front of the
        // ESTOP. A line that drains holds at most the frame on its way out.
        if (!draining()) {
            port_.clearOutput();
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
    // What the OS does not take now, the port keeps and writes when it has room.
    if (!port_.write(buf + 1 - lead, n)) return kClosed;
    needDelimiter_ = false;
    ++framesSent_;
    const std::int64_t now = monotonicUs();
    if (lastSendUs_ != 0) sendGaps_.add(static_cast<std::uint64_t>(now - lastSendUs_));
    lastSendUs_ = now;
    return seq;
}

void SerialLink::flush(int ms) {
    if (port_.isOpen() && port_.bytesToWrite() > 0) port_.waitForBytesWritten(ms);
}

void SerialLink::onReceived(const std::uint8_t* p, std::size_t left, qint64 atUs) {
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

void SerialLink::onLost(const QString& reason) { emit deviceLost(reason); }

}  // namespace trigrasp::hw
