#pragma once

#include <memory>
#include <string>

#include "engine/hw/byte_order.h"

namespace dyret::hw {

/// A bidirectional byte stream to a device: a serial port, a TCP socket, a pseudo-terminal.
class ByteLink {
 public:
  virtual ~ByteLink() = default;
  /// Writes all bytes (blocking up to a short timeout). @throws HardwareError when the link is gone
  virtual void write(const Bytes& bytes) = 0;
  /// Appends what arrives within `timeout_ms` (0: only what is already there) to `out`; returns
  /// the number of bytes read. @throws HardwareError when the link is gone
  virtual std::size_t read(Bytes& out, int timeout_ms) = 0;
  /// Discards bytes that arrived but were not read.
  virtual void discardInput() = 0;
  virtual const std::string& description() const = 0;
  /// For poll() over several links (the emulator's event loop).
  virtual int fileDescriptor() const = 0;
};

/// Opens "tcp://HOST:PORT" as a TCP connection or anything else as a serial device at `baud`
/// (raw 8N1, no flow control). @throws HardwareError naming the port and the reason
std::unique_ptr<ByteLink> openLink(const std::string& spec, int baud);

}  // namespace dyret::hw
