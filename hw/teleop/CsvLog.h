// CSV log of every COMMAND sent and TELEMETRY received by a session, with
// host timestamps. Lines are formatted into a fixed buffer after the frame
// went out (never before a COMMAND is written); see CsvFile.
#pragma once

#include <QString>

#include "hw/link/Session.h"
#include "hw/teleop/CsvFile.h"

namespace trigrasp::hw {

class CsvLog : public CsvFile {
public:
    using CsvFile::CsvFile;

    /// Creates or truncates path and writes the header; false with error set.
    bool open(const QString& path, QString& error) { return openWithHeader(path, header(), error); }
    void attach(Session& session);

    static const char* header();

private:
    void write(const char* kind, qint64 hostUs, std::uint32_t frameUs, unsigned bits,
               const Floats9& tips, const Floats9& forces);
};

}  // namespace trigrasp::hw
