#include "hw/teleop/CsvLog.h"

#include <cstdio>

namespace trigrasp::hw {

const char* CsvLog::header() {
    return "host_us,frame,frame_us,bits,tip1_x,tip1_y,tip1_z,tip2_x,tip2_y,tip2_z,tip3_x,tip3_y,"
           "tip3_z,"
           "f1_x,f1_y,f1_z,f2_x,f2_y,f2_z,f3_x,f3_y,f3_z\n";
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
    if (!isOpen()) return;
    char line[640];
    int n = std::snprintf(line, sizeof line, "%lld,%s,%u,%u",
                          static_cast<long long>(sinceOpenUs(hostUs)), kind, frameUs, bits);
    for (float v : tips)
        n += std::snprintf(line + n, sizeof line - std::size_t(n), ",%.9g", double(v));
    for (float v : forces)
        n += std::snprintf(line + n, sizeof line - std::size_t(n), ",%.9g", double(v));
    line[n++] = '\n';
    writeLine(line, std::size_t(n));
}

}  // namespace trigrasp::hw
