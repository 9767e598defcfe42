#include "hw/dxllink/DxlPort.h"

#include "hw/link/Clock.h"
#include "hw/link/SerialLink.h"

namespace trigrasp::hw {

DxlPort::DxlPort(QObject* parent) : QObject(parent) {
    connect(&port_, &TtyPort::received, this, &DxlPort::onReceived);
    connect(&port_, &TtyPort::lost, this, &DxlPort::deviceLost);
}

DxlPort::~DxlPort() { close(); }

bool DxlPort::open(const QString& port, int baud, QString& error) {
    close();
    if (baud < kMinBaud || baud > kMaxBaud) {
        error = tr("baud rate %1: expected %2 to %3 for a DYNAMIXEL bus")
                    .arg(baud)
                    .arg(kMinBaud)
                    .arg(kMaxBaud);
        return false;
    }
    QString why;
    if (!port_.open(SerialLink::devicePath(port), baud, why)) {
        error = tr("cannot open %1: %2").arg(port, why);
        return false;
    }
    decoder_.clear();
    return true;
}

void DxlPort::close() {
    if (port_.isOpen()) port_.close();
}

bool DxlPort::send(const std::uint8_t* bytes, std::size_t n) {
    if (!port_.isOpen() || n == 0 || !port_.write(bytes, n)) return false;
    bytesSent_ += n;
    return true;
}

void DxlPort::drain(int ms) {
    if (port_.isOpen() && port_.bytesToWrite() > 0) port_.waitForBytesWritten(ms);
}

void DxlPort::pump(int ms) {
    if (port_.isOpen()) port_.waitForReadyRead(ms);
}

void DxlPort::onReceived(const std::uint8_t* data, std::size_t n, qint64 atUs) {
    std::size_t used = 0;
    while (used < n) {
        used += decoder_.feed(data + used, n - used);
        while (decoder_.next(packet_)) {
            emit packetReceived(packet_, atUs);
            if (!port_.isOpen()) return;  // a handler closed the port
        }
    }
}

}  // namespace trigrasp::hw
