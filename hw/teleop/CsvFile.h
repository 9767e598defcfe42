// The file behind the teleoperation CSV logs: created or truncated with its
// header, written a whole line at a time from a fixed buffer, flushed every
// 100 ms and on close, so an interrupted run loses nothing already logged.
#pragma once

#include <QObject>
#include <QString>
#include <QTimer>
#include <cstdio>

namespace trigrasp::hw {

class CsvFile : public QObject {
    Q_OBJECT
public:
    explicit CsvFile(QObject* parent = nullptr);
    ~CsvFile() override;

    void flush();
    void close();
    std::uint64_t lines() const { return lines_; }

protected:
    /// Creates or truncates path and writes header; false with error set.
    bool openWithHeader(const QString& path, const char* header, QString& error);
    bool isOpen() const { return file_ != nullptr; }
    /// Host microseconds since the file was opened.
    qint64 sinceOpenUs(qint64 hostUs) const { return hostUs - startUs_; }
    /// Appends n bytes (one whole line, its newline included).
    void writeLine(const char* line, std::size_t n);

private:
    std::FILE* file_ = nullptr;
    QTimer flushTimer_;
    std::uint64_t lines_ = 0;
    qint64 startUs_ = 0;
};

}  // namespace trigrasp::hw
