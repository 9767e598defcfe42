#include "hw/link/SerialLink.h"

#include "hw/link/Clock.h"

#include <QFileInfo>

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
        error = path == port ? tr("cannot open %1: %2").arg(port, port_.errorString())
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
    return true;
}

void SerialLink::close() {
    if (port_.isOpen()) port_.close();
}

int SerialLink::send(const Message& m) {
    if (!port_.isOpen()) return -1;
    std::uint8_t buf[kMaxWireFrame];
    const std::uint16_t seq = txSeq_.take();
    const std::size_t n = encodeFrame(m, seq, buf);
    if (port_.write(reinterpret_cast<const char*>(buf), static_cast<qint64>(n)) != static_cast<qint64>(n))
        return -1;
    port_.flush();  // hand the bytes to the OS now, without blocking
    ++framesSent_;
    return seq;
}

void SerialLink::flush(int ms) {
    if (port_.isOpen() && port_.bytesToWrite() > 0) port_.waitForBytesWritten(ms);
}

void SerialLink::onReadyRead() {
    const qint64 atUs = monotonicUs();
    for (;;) {
        const qint64 got = port_.read(reinterpret_cast<char*>(rx_.data()), static_cast<qint64>(rx_.size()));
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
    const QString reason = port_.errorString();
    if (e == QSerialPort::OpenError || e == QSerialPort::DeviceNotFoundError ||
        e == QSerialPort::PermissionError)
        return;  // reported by open()
    close();
    emit deviceLost(reason);
}

}  // namespace trigrasp::hw
