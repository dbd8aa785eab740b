#include "engine/hw/pseudo_terminal.h"

#include <fcntl.h>
#include <stdlib.h>
#include <termios.h>
#include <unistd.h>

#include <cerrno>
#include <cstring>

#include "engine/core/error.h"

namespace dyret::hw {

PseudoTerminal::PseudoTerminal(const std::string& name) {
  const int master = ::posix_openpt(O_RDWR | O_NOCTTY | O_CLOEXEC);
  if (master < 0 || ::grantpt(master) != 0 || ::unlockpt(master) != 0) {
    throw HardwareError(name + ": cannot create a pseudo-terminal: " + std::strerror(errno));
  }
  const char* slave = ::ptsname(master);
  if (slave == nullptr) {
    ::close(master);
    throw HardwareError(name + ": pseudo-terminal without a name");
  }
  path_ = slave;
  // Raw on both sides: no echo, no line editing, no CR/LF translation of binary protocols.
  keep_open_fd_ = ::open(path_.c_str(), O_RDWR | O_NOCTTY | O_CLOEXEC);
  termios tio{};
  if (keep_open_fd_ >= 0 && ::tcgetattr(keep_open_fd_, &tio) == 0) {
    ::cfmakeraw(&tio);
    ::tcsetattr(keep_open_fd_, TCSANOW, &tio);
  }
  if (::tcgetattr(master, &tio) == 0) {
    ::cfmakeraw(&tio);
    ::tcsetattr(master, TCSANOW, &tio);
  }
  ::fcntl(master, F_SETFL, ::fcntl(master, F_GETFL) | O_NONBLOCK);
  link_ = makeFdLink(master, name + " (" + path_ + ")");
}

PseudoTerminal::~PseudoTerminal() {
  link_.reset();
  if (keep_open_fd_ >= 0) {
    ::close(keep_open_fd_);
  }
}

}  // namespace dyret::hw
