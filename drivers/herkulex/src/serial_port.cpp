#include "graspkit/herkulex/serial_port.hpp"

#include <fcntl.h>
#include <linux/serial.h>
#include <poll.h>
#include <sys/ioctl.h>
#include <termios.h>
#include <unistd.h>

#include <cerrno>
#include <chrono>
#include <cmath>
#include <cstring>
#include <stdexcept>

#include "graspkit/herkulex/protocol.hpp"

namespace graspkit::herkulex {
namespace {

speed_t standard_speed(int baud) {
  switch (baud) {
    case 57600:
      return B57600;
    case 115200:
      return B115200;
    case 500000:
      return B500000;
    default:
      return 0;
  }
}

std::runtime_error port_error(const std::string& device, const std::string& what, int err) {
  return std::runtime_error("serial port " + device + ": " + what + ": " + std::strerror(err));
}

int to_poll_ms(double seconds) {
  if (seconds <= 0) return 0;
  return static_cast<int>(std::ceil(seconds * 1000.0));
}

}  // namespace

SerialPort::SerialPort(std::string device, int baud) : device_(std::move(device)), baud_(baud) {
  if (!is_supported_baud(baud)) {
    throw std::runtime_error("serial port " + device_ + ": baud " + std::to_string(baud) +
                             " is not a HerkuleX rate (" + supported_bauds_text() + ")");
  }
  fd_ = ::open(device_.c_str(), O_RDWR | O_NOCTTY | O_NONBLOCK | O_CLOEXEC);
  if (fd_ < 0) throw port_error(device_, "cannot open", errno);
  try {
    if (!isatty(fd_))
      throw std::runtime_error("serial port " + device_ + ": not a terminal device");
    termios tio{};
    if (tcgetattr(fd_, &tio) != 0) throw port_error(device_, "tcgetattr", errno);
    cfmakeraw(&tio);
    tio.c_cflag &= ~static_cast<tcflag_t>(PARENB | CSTOPB | CSIZE | CRTSCTS);
    tio.c_cflag |= CS8 | CLOCAL | CREAD;
    tio.c_iflag &= ~static_cast<tcflag_t>(IXON | IXOFF | IXANY);
    tio.c_cc[VMIN] = 0;
    tio.c_cc[VTIME] = 0;
    const speed_t speed = standard_speed(baud);
    if (speed != 0) {
      cfsetispeed(&tio, speed);
      cfsetospeed(&tio, speed);
    }
    if (tcsetattr(fd_, TCSANOW, &tio) != 0) throw port_error(device_, "tcsetattr", errno);
    if (speed == 0) {
      if (const int err = set_custom_baud(fd_, baud); err != 0) {
        throw port_error(device_, "setting " + std::to_string(baud) + " baud (termios2)", err);
      }
    }
    serial_struct ser{};
    if (ioctl(fd_, TIOCGSERIAL, &ser) == 0) {
      ser.flags |= ASYNC_LOW_LATENCY;
      if (ioctl(fd_, TIOCSSERIAL, &ser) != 0) {
        notes_.push_back("low latency refused: " + std::string(std::strerror(errno)));
      }
    } else {
      notes_.push_back("no low-latency control on this device (a pty or a plain tty)");
    }
    tcflush(fd_, TCIOFLUSH);
  } catch (...) {
    ::close(fd_);
    fd_ = -1;
    throw;
  }
}

SerialPort::~SerialPort() {
  if (fd_ >= 0) ::close(fd_);
}

std::string SerialPort::description() const {
  return device_ + " at " + std::to_string(baud_) + " baud";
}

void SerialPort::write_all(std::span<const std::uint8_t> bytes) {
  // One write(2) normally takes the whole packet into the tty buffer, which keeps packets whole
  // even if a signal handler writes a torque-off packet in between two of them.
  std::size_t done = 0;
  const auto deadline = std::chrono::steady_clock::now() + std::chrono::seconds(1);
  while (done < bytes.size()) {
    const ssize_t n = ::write(fd_, bytes.data() + done, bytes.size() - done);
    if (n > 0) {
      done += static_cast<std::size_t>(n);
      continue;
    }
    if (n < 0 && errno != EAGAIN && errno != EINTR) throw port_error(device_, "write", errno);
    if (std::chrono::steady_clock::now() > deadline) {
      throw std::runtime_error("serial port " + device_ + ": write stalled for 1 s (" +
                               std::to_string(done) + " of " + std::to_string(bytes.size()) +
                               " bytes sent)");
    }
    pollfd pfd{fd_, POLLOUT, 0};
    ::poll(&pfd, 1, 10);
  }
}

std::size_t SerialPort::read_some(std::span<std::uint8_t> out, double timeout_s) {
  const auto deadline =
      std::chrono::steady_clock::now() + std::chrono::duration<double>(std::max(0.0, timeout_s));
  for (;;) {
    const ssize_t n = ::read(fd_, out.data(), out.size());
    if (n > 0) return static_cast<std::size_t>(n);
    if (n < 0 && errno != EAGAIN && errno != EINTR) throw port_error(device_, "read", errno);
    const double left =
        std::chrono::duration<double>(deadline - std::chrono::steady_clock::now()).count();
    if (left <= 0) return 0;
    pollfd pfd{fd_, POLLIN, 0};
    const int r = ::poll(&pfd, 1, to_poll_ms(left));
    if (r < 0 && errno != EINTR) throw port_error(device_, "poll", errno);
    if (r > 0 && (pfd.revents & (POLLERR | POLLNVAL))) {
      throw std::runtime_error("serial port " + device_ + ": device error (unplugged?)");
    }
  }
}

std::size_t SerialPort::drain_input() {
  std::size_t total = 0;
  std::uint8_t buf[256];
  for (;;) {
    const ssize_t n = ::read(fd_, buf, sizeof buf);
    if (n <= 0) return total;
    total += static_cast<std::size_t>(n);
  }
}

}  // namespace graspkit::herkulex
