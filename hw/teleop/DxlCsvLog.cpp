#include "hw/teleop/DxlCsvLog.h"

#include <cstdio>
#include <string>

namespace trigrasp::hw {

bool DxlCsvLog::open(const QString& path, const std::vector<ServoChannel>& servos, QString& error) {
    // Appended piece by piece: GCC 12 warns (-Wrestrict, wrongly) on chains of string +.
    std::string h = "host_us,forces";
    const char* axes[] = {"_x", "_y", "_z"};
    for (const char* what : {"tip", "target", "f"})
        for (int j = 1; j <= 3; ++j)
            for (const char* axis : axes) {
                h.append(",").append(what).append(std::to_string(j)).append(axis);
            }
    for (const char* what : {"q_", "goal_current_", "present_current_"})
        for (const ServoChannel& s : servos) h.append(",").append(what).append(s.joint);
    h += '\n';
    return openWithHeader(path, h.c_str(), error);
}

void DxlCsvLog::attach(DxlSession& session) {
    connect(&session, &DxlSession::frameWritten, this, &DxlCsvLog::write);
}

void DxlCsvLog::write(const DxlFrame& f) {
    if (!isOpen()) return;
    char line[4096];
    std::size_t n =
        std::size_t(std::snprintf(line, sizeof line, "%lld,%d",
                                  static_cast<long long>(sinceOpenUs(f.hostUs)), f.forces ? 1 : 0));
    auto put = [&](double v) {
        if (n + 32 < sizeof line)
            n += std::size_t(std::snprintf(line + n, sizeof line - n, ",%.9g", v));
    };
    for (float v : f.measured.tipsM) put(v);
    for (float v : f.command.tipsM) put(v);
    for (float v : f.command.forcesN) put(f.forces ? double(v) : 0.0);
    for (int i = 0; i < f.count; ++i) put(f.jointRad[i]);
    for (int i = 0; i < f.count; ++i) put(f.goalCurrentA[i]);
    for (int i = 0; i < f.count; ++i) put(f.presentCurrentA[i]);
    line[n++] = '\n';
    writeLine(line, n);
}

}  // namespace trigrasp::hw
