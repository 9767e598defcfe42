// CSV log of every COMMAND sent and TELEMETRY received by a session, with
// host timestamps. Lines are formatted into a fixed buffer after the frame
// went out (never before a COMMAND is written); the file is flushed every
// 100 ms and on close, so an interrupted run loses nothing already logged.
#pragma once

#include <QObject>
#include <QString>
#include <QTimer>
#include <cstdio>

#include "hw/link/Session.h"

namespace trigrasp::hw {

class CsvLog : public QObject {
    Q_OBJECT
public:
    explicit CsvLog(QObject* parent = nullptr);
    ~CsvLog() override;

    /// Creates or truncates path and writes the header; false with error set.
    bool open(const QString& path, QString& error);
    void attach(Session& session);
    void flush();
    void close();
    std::uint64_t lines() const { return lines_; }

    static const char* header();

private:
    void write(const char* kind, qint64 hostUs, std::uint32_t frameUs, unsigned bits,
               const Floats9& tips, const Floats9& forces);

    std::FILE* file_ = nullptr;
    QTimer flushTimer_;
    std::uint64_t lines_ = 0;
    qint64 startUs_ = 0;
};

}  // namespace trigrasp::hw
