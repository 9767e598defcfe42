// CSV log of the DYNAMIXEL backend: one line per frame after its SYNC WRITE
// went out: the fingertips measured (forward kinematics), the targets and
// forces sent, and for each servo its joint position (rad), goal current and
// present current (A). Formatted into a fixed buffer; see CsvFile.
#pragma once

#include <QString>
#include <vector>

#include "hw/dxllink/DxlSession.h"
#include "hw/teleop/CsvFile.h"

namespace trigrasp::hw {

class DxlCsvLog : public CsvFile {
public:
    using CsvFile::CsvFile;

    /// Creates or truncates path and writes the header (columns named after
    /// the servos' joints); false with error set.
    bool open(const QString& path, const std::vector<ServoChannel>& servos, QString& error);
    void attach(DxlSession& session);

private:
    void write(const DxlFrame& f);
};

}  // namespace trigrasp::hw
