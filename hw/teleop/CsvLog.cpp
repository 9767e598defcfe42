#include "hw/teleop/CsvLog.h"

#include <cerrno>
#include <cstring>

#include "hw/link/Clock.h"

namespace trigrasp::hw {

CsvLog::CsvLog(QObject* parent) : QObject(parent) {
    connect(&flushTimer_, &QTimer::timeout, this, &CsvLog::flush);
}

CsvLog::~CsvLog() { close(); }

const char* CsvLog::header() {
    return "host_us,frame,frame_us,bits,tip1_x,tip1_y,tip1_z,tip2_x,tip2_y,tip2_z,tip3_x,tip3_y,"
           "tip3_z,"
           "f1_x,f1_y,f1_z,f2_x,f2_y,f2_z,f3_x,f3_y,f3_z\n";
}

bool CsvLog::open(const QString& path, QString& error) {
    close();
    file_ = std::fopen(path.toLocal8Bit().constData(), "w");
    if (!file_) {
        error = tr("cannot write the log %1: %2")
                    .arg(path, QString::fromLocal8Bit(std::strerror(errno)));
        return false;
    }
    std::setvbuf(file_, nullptr, _IOFBF, 1 << 16);
    std::fputs(header(), file_);
    startUs_ = monotonicUs();
    flushTimer_.start(100);
    return true;
}

void CsvLog::attach(Session& session) {
    connect(&session, &Session::commandSent, this, [this](const Command& c, qint64 at) {
        write("COMMAND", at, c.tUs, c.flags, c.tipsM, c.forcesN);
    });
    connect(&session, &Session::telemetryReceived, this, [this](const Telemetry& t, qint64 at) {
        write("TELEMETRY", at, t.tUs, t.status, t.tipsM, t.forcesN);
    });
}

void CsvLog::write(const char* kind, qint64 hostUs, std::uint32_t frameUs, unsigned bits,
                   const Floats9& tips, const Floats9& forces) {
    if (!file_) return;
    char line[640];
    int n = std::snprintf(line, sizeof line, "%lld,%s,%u,%u",
                          static_cast<long long>(hostUs - startUs_), kind, frameUs, bits);
    for (float v : tips)
        n += std::snprintf(line + n, sizeof line - std::size_t(n), ",%.9g", double(v));
    for (float v : forces)
        n += std::snprintf(line + n, sizeof line - std::size_t(n), ",%.9g", double(v));
    line[n++] = '\n';
    std::fwrite(line, 1, std::size_t(n), file_);
    ++lines_;
}

void CsvLog::flush() {
    if (file_) std::fflush(file_);
}

void CsvLog::close() {
    flushTimer_.stop();
    if (file_) std::fclose(file_);
    file_ = nullptr;
}

}  // namespace trigrasp::hw
