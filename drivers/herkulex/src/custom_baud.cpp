// Only this file sees the kernel's termios2; see serial_port.hpp.
#include <asm/termbits.h>
#include <sys/ioctl.h>

#include <cerrno>

#include "graspkit/herkulex/serial_port.hpp"

namespace graspkit::herkulex {

int set_custom_baud(int fd, int baud) {
  struct termios2 tio {};
  if (ioctl(fd, TCGETS2, &tio) != 0) return errno;
  tio.c_cflag &= ~static_cast<tcflag_t>(CBAUD);
  tio.c_cflag |= BOTHER;
  tio.c_ispeed = static_cast<speed_t>(baud);
  tio.c_ospeed = static_cast<speed_t>(baud);
  if (ioctl(fd, TCSETS2, &tio) != 0) return errno;
  return 0;
}

}  // namespace graspkit::herkulex
