#include "hw/teleop/CsvFile.h"

#include <cerrno>
#include <cstring>

#include "hw/link/Clock.h"

namespace trigrasp::hw {

CsvFile::CsvFile(QObject* parent) : QObject(parent) {
    connect(&flushTimer_, &QTimer::timeout, this, &CsvFile::flush);
}

CsvFile::~CsvFile() { close(); }

bool CsvFile::openWithHeader(const QString& path, const char* header, QString& error) {
    close();
    file_ = std::fopen(path.toLocal8Bit().constData(), "w");
    if (!file_) {
        error = tr("cannot write the log %1: %2")
                    .arg(path, QString::fromLocal8Bit(std::strerror(errno)));
        return false;
    }
    std::setvbuf(file_, nullptr, _IOFBF, 1 << 16);
    std::fputs(header, file_);
    lines_ = 0;
    startUs_ = monotonicUs();
    flushTimer_.start(100);
    return true;
}

void CsvFile::writeLine(const char* line, std::size_t n) {
    if (!file_) return;
    std::fwrite(line, 1, n, file_);
    ++lines_;
}

void CsvFile::flush() {
    if (file_) std::fflush(file_);
}

void CsvFile::close() {
    flushTimer_.stop();
    if (file_) std::fclose(file_);
    file_ = nullptr;
}

}  // namespace trigrasp::hw
