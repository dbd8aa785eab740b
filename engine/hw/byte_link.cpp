#include "engine/hw/byte_link.h"

#include <arpa/inet.h>
#include <fcntl.h>
#include <netdb.h>
#include <poll.h>
#include <sys/socket.h>
#include <termios.h>
#include <unistd.h>

#include <cerrno>
#include <cstring>

#include "engine/core/error.h"
#include "engine/hw/pseudo_terminal.h"

namespace dyret::hw {

namespace {

std::string errnoText() {
  return std::strerror(errno);
}

speed_t baudConstant(int baud) {
  switch (baud) {
    case 9600:
      return B9600;
    case 57600:
      return B57600;
    case 115200:
      return B115200;
    case 230400:
      return B230400;
    case 460800:
      return B460800;
    case 921600:
      return B921600;
    case 1000000:
      return B1000000;
    case 2000000:
      return B2000000;
    default:
      return B0;
  }
}

/// A file descriptor read and written with poll(): serial ports, sockets and PTYs alike.
class FdLink : public ByteLink {
 public:
  FdLink(int fd, std::string description) : fd_(fd), description_(std::move(description)) {}
  ~FdLink() override { ::close(fd_); }

  void write(const Bytes& bytes) override {
    std::size_t sent = 0;
    while (sent < bytes.size()) {
      const ssize_t n = ::write(fd_, bytes.data() + sent, bytes.size() - sent);
      if (n > 0) {
        sent += std::size_t(n);
        continue;
      }
      if (n < 0 && (errno == EAGAIN || errno == EINTR)) {
        pollfd p{fd_, POLLOUT, 0};
        if (::poll(&p, 1, 200) == 0) {
          throw HardwareError(description_ + ": write timed out");
        }
        continue;
      }
      throw HardwareError(description_ + ": write failed: " + errnoText());
    }
  }

  std::size_t read(Bytes& out, int timeout_ms) override {
    pollfd p{fd_, POLLIN, 0};
    const int ready = ::poll(&p, 1, timeout_ms);
    if (ready < 0) {
      if (errno == EINTR)
        return 0;
      throw HardwareError(description_ + ": poll failed: " + errnoText());
    }
    if (ready == 0) {
      return 0;
    }
    std::uint8_t buffer[4096];
    const ssize_t n = ::read(fd_, buffer, sizeof buffer);
    if (n > 0) {
      out.insert(out.end(), buffer, buffer + n);
      return std::size_t(n);
    }
    if (n < 0 && (errno == EAGAIN || errno == EINTR)) {
      return 0;
    }
    throw HardwareError(
        description_ + (n == 0 ? ": the device closed the link" : ": read failed: " + errnoText()));
  }

  void discardInput() override {
    Bytes drop;
    while (read(drop, 0) > 0) {
      drop.clear();
    }
  }

  const std::string& description() const override { return description_; }
  int fileDescriptor() const override { return fd_; }

 private:
  int fd_;
  std::string description_;
};

std::unique_ptr<ByteLink> openSerial(const std::string& path, int baud) {
  const speed_t speed = baudConstant(baud);
  if (speed == B0) {
    throw HardwareError(path + ": unsupported baud rate " + std::to_string(baud));
  }
  const int fd = ::open(path.c_str(), O_RDWR | O_NOCTTY | O_NONBLOCK | O_CLOEXEC);
  if (fd < 0) {
    throw HardwareError(path + ": cannot open: " + errnoText());
  }
  termios tio{};
  if (::tcgetattr(fd, &tio) != 0) {
    const std::string why = errnoText();
    ::close(fd);
    throw HardwareError(path + ": not a serial port: " + why);
  }
  ::cfmakeraw(&tio);
  tio.c_cflag |= CLOCAL | CREAD;
  tio.c_cflag &= ~(CSTOPB | CRTSCTS | PARENB);
  tio.c_cc[VMIN] = 0;
  tio.c_cc[VTIME] = 0;
  ::cfsetispeed(&tio, speed);
  ::cfsetospeed(&tio, speed);
  if (::tcsetattr(fd, TCSANOW, &tio) != 0) {
    const std::string why = errnoText();
    ::close(fd);
    throw HardwareError(path + ": cannot configure " + std::to_string(baud) + " baud: " + why);
  }
  ::tcflush(fd, TCIOFLUSH);
  return std::make_unique<FdLink>(fd, path);
}

std::unique_ptr<ByteLink> openTcp(const std::string& spec) {
  const std::string rest = spec.substr(6);
  const auto colon = rest.rfind(':');
  if (colon == std::string::npos || colon == 0 || colon + 1 == rest.size()) {
    throw HardwareError(spec + ": expected tcp://HOST:PORT");
  }
  const std::string host = rest.substr(0, colon);
  const std::string port = rest.substr(colon + 1);
  addrinfo hints{};
  hints.ai_family = AF_UNSPEC;
  hints.ai_socktype = SOCK_STREAM;
  addrinfo* found = nullptr;
  if (::getaddrinfo(host.c_str(), port.c_str(), &hints, &found) != 0 || found == nullptr) {
    throw HardwareError(spec + ": cannot resolve " + host + ":" + port);
  }
  int fd = -1;
  for (addrinfo* a = found; a != nullptr && fd < 0; a = a->ai_next) {
    fd = ::socket(a->ai_family, a->ai_socktype | SOCK_CLOEXEC, a->ai_protocol);
    if (fd >= 0 && ::connect(fd, a->ai_addr, a->ai_addrlen) != 0) {
      ::close(fd);
      fd = -1;
    }
  }
  ::freeaddrinfo(found);
  if (fd < 0) {
    throw HardwareError(spec + ": cannot connect: " + errnoText());
  }
  ::fcntl(fd, F_SETFL, ::fcntl(fd, F_GETFL) | O_NONBLOCK);
  return std::make_unique<FdLink>(fd, spec);
}

}  // namespace

std::unique_ptr<ByteLink> makeFdLink(int fd, const std::string& description) {
  return std::make_unique<FdLink>(fd, description);
}

std::unique_ptr<ByteLink> openLink(const std::string& spec, int baud) {
  if (spec.empty()) {
    throw HardwareError("no port given");
  }
  if (spec.rfind("tcp://", 0) == 0) {
    return openTcp(spec);
  }
  return openSerial(spec, baud);
}

}  // namespace dyret::hw
