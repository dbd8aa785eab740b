#pragma once

#include <optional>
#include <vector>

#include "engine/hw/byte_link.h"
#include "engine/hw/xsens_protocol.h"
#include "engine/sim/imu_model.h"

namespace dyret::hw {

/// The host side of the Xsens MTi: configures the outputs it needs (it does not trust what the
/// device has stored), then reads MTData2.
/// An MTData2 sample as the engine's ImuSample: Xsens Euler angles as they are (the engine's
/// Attitude is the Xsens convention), or from the quaternion when no Euler angles came; sample
/// time fine in seconds.
ImuSample imuSampleOf(const xsens::ImuData& data);

class ImuClient {
 public:
  explicit ImuClient(ByteLink& link) : link_(link) {}

  /// GoToConfig, SetOutputConfiguration at `rate_hz`, GoToMeasurement, each acknowledged.
  /// @throws HardwareError when an acknowledgement does not come or the device reports an error
  void configure(std::uint16_t rate_hz, int timeout_ms = 2000);

  /// Reads what has arrived; returns the MTData2 samples in it (oldest first).
  std::vector<xsens::ImuData> poll(int timeout_ms = 0);
  std::size_t checksumErrors() const { return parser_.checksumErrors(); }

 private:
  void request(std::uint8_t mid, const Bytes& data, std::uint8_t ack, int timeout_ms);

  ByteLink& link_;
  xsens::MessageParser parser_;
};

}  // namespace dyret::hw
