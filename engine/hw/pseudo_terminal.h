#pragma once

#include <memory>
#include <string>

#include "engine/hw/byte_link.h"

namespace dyret::hw {

/// The device end of a pseudo-terminal: what the emulated robot reads and writes. The other end
/// (`devicePath()`, e.g. /dev/pts/7) is opened by the host like any serial port.
class PseudoTerminal {
 public:
  /// @throws HardwareError when the system has no pseudo-terminals left
  explicit PseudoTerminal(const std::string& name);
  ~PseudoTerminal();
  PseudoTerminal(const PseudoTerminal&) = delete;
  PseudoTerminal& operator=(const PseudoTerminal&) = delete;

  const std::string& devicePath() const { return path_; }
  ByteLink& link() { return *link_; }

 private:
  std::unique_ptr<ByteLink> link_;
  int keep_open_fd_{-1};  ///< the host's end, held so reads never fail while no host is attached
  std::string path_;
};

/// Links a file descriptor the caller opened (takes ownership).
std::unique_ptr<ByteLink> makeFdLink(int fd, const std::string& description);

}  // namespace dyret::hw
