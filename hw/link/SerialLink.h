// The host's byte pipe to the hand: a QSerialPort, the frame decoder on its
// input, the sender's seq counter and the receiver's gap counter. Reading
// and writing use fixed buffers; nothing blocks except flush().
#pragma once

#include <QObject>
#include <QSerialPort>
#include <QString>
#include <array>
#include <cstdint>

#include "hw/codec/FrameDecoder.h"
#include "hw/codec/GapHistogram.h"
#include "hw/codec/SeqTracker.h"

namespace trigrasp::hw {

class SerialLink : public QObject {
    Q_OBJECT
public:
    explicit SerialLink(QObject* parent = nullptr);
    ~SerialLink() override;

    /// Opens port at baud, 8N1, no flow control. On failure error says why.
    bool open(const QString& port, int baud, QString& error);
    /// What open() opens for port: an absolute path as is; a relative one
    /// against the working directory; a bare name not found there in /dev/.
    static QString devicePath(const QString& port);
    void close();
    bool isOpen() const { return port_.isOpen(); }
    QString portName() const { return portName_; }
    int baud() const { return baud_; }

    static constexpr int kClosed = -1;  ///< send(): the port is closed or refused the bytes
    static constexpr int kNotDraining =
        -2;  ///< send(): the previous frame has not left; nothing queued

    /// Encodes with the next seq and queues it; returns the seq used, or
    /// kClosed, or kNotDraining when output from before is still waiting (in
    /// Qt's buffer, an OS buffer that takes no more, or more than one frame
    /// in the driver): a frame is never queued behind another, so nothing
    /// goes out stale. ESTOP is never refused: on a line that is not
    /// draining it discards what is queued and goes next. The first frame
    /// after open() or a discard starts with a 0x00 delimiter so the hand's
    /// decoder resynchronises.
    int send(const Message& m);
    /// Frames send() refused with kNotDraining.
    std::uint64_t framesSkipped() const { return skipped_; }
    /// Next frame from this host gets seq 0 (just before a HELLO).
    void restartSeq() { txSeq_.reset(); }
    /// Waits up to ms for queued bytes to leave (only when closing).
    void flush(int ms);

    const DecoderStats& decoderStats() const { return decoder_.stats(); }
    const SeqTracker& rxSeq() const { return rxSeq_; }
    std::uint64_t framesSent() const { return framesSent_; }
    /// The time between consecutive frames sent on this port since it was
    /// last opened (the host's side of the hand's watchdog).
    const GapHistogram& sendGaps() const { return sendGaps_; }

signals:
    /// A valid frame; receivedUs is the monotonicUs() when its bytes were read.
    void frameReceived(const trigrasp::hw::Message& m, qint64 receivedUs);
    /// The device went away or failed; the port is closed already.
    void deviceLost(const QString& reason);

private:
    bool draining() const;
    bool osWritable() const;
    void onReadyRead();
    void onError(QSerialPort::SerialPortError e);

    QSerialPort port_;
    QString portName_;
    int baud_ = 0;
    FrameDecoder decoder_;
    SeqCounter txSeq_;
    SeqTracker rxSeq_;
    std::uint64_t framesSent_ = 0;
    std::uint64_t skipped_ = 0;
    GapHistogram sendGaps_;
    std::int64_t lastSendUs_ = 0;  ///< 0: nothing sent since open()
    bool needDelimiter_ = false;
    std::array<std::uint8_t, 4096> rx_{};
};

}  // namespace trigrasp::hw
