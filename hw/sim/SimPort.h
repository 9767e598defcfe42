// The simulator's end of the line: a pseudo-terminal it creates (optionally
// reachable through a symlink) or a serial device it opens, raw 8N1.
#pragma once

#include <string>

namespace trigrasp::hw::sim {

class SimPort {
public:
    ~SimPort() { close(); }

    /// Creates a pty; returns false with error() set. linkPath may be empty.
    bool openPty(const std::string& linkPath);
    /// Opens an existing serial device at baud.
    bool openDevice(const std::string& path, int baud);
    /// Closes the line: the host sees the device disappear.
    void close();

    int fd() const { return fd_; }
    /// The path the host opens: the pty's slave name or the device.
    const std::string& path() const { return path_; }
    const std::string& error() const { return error_; }

private:
    bool fail(const std::string& what);

    int fd_ = -1;
    int slaveKeepAlive_ = -1;  ///< keeps the pty readable while the host reopens it
    std::string path_;
    std::string link_;
    std::string error_;
};

}  // namespace trigrasp::hw::sim
