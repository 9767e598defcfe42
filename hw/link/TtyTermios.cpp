// setRawTty: Linux's termios2 interface, which takes any baud rate (BOTHER).
// Its header cannot share a file with <termios.h>, hence a file of its own.
#include <asm/termbits.h>
#include <sys/ioctl.h>

namespace trigrasp::hw {

bool setRawTty(int fd, int baud) {
    termios2 t{};
    if (::ioctl(fd, TCGETS2, &t) != 0) return false;
    t.c_iflag = 0;  // no break, parity, CR/NL or XON/XOFF processing
    t.c_oflag = 0;
    t.c_lflag = 0;  // not canonical, no echo, no signals
    t.c_cflag &= ~tcflag_t(CBAUD | CIBAUD | CSIZE | PARENB | CSTOPB | CRTSCTS);
    t.c_cflag |= BOTHER | CS8 | CREAD | CLOCAL;
    t.c_ispeed = t.c_ospeed = static_cast<speed_t>(baud);
    t.c_cc[VMIN] = 0;  // a read returns what is there
    t.c_cc[VTIME] = 0;
    return ::ioctl(fd, TCSETS2, &t) == 0;
}

}  // namespace trigrasp::hw
