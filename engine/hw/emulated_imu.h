#pragma once

#include <cstdint>
#include <string>
#include <vector>

#include "engine/hw/xsens_protocol.h"
#include "engine/sim/imu_model.h"

namespace dyret::hw {

/// An emulated Xsens MTi-30 on its Xbus link: the Config/Measurement states, the device
/// requests (device ID, product code, firmware revision, legacy configuration), the output
/// configuration (set, echoed as applied, requested back) and MTData2 built from exactly the
/// configured outputs at their rates and precisions. It turns samples into bytes; when samples
/// come is the emulator's clock.
class EmulatedImu {
 public:
  struct Output {
    std::uint16_t id{0};
    std::uint16_t rate_hz{0xFFFF};  ///< as applied (0xFFFF: with every message)
    int every_nth_sample{1};
  };

  /// `sample_rate_hz`: the rate of the samples the emulator hands in (the simulated IMU's).
  explicit EmulatedImu(double sample_rate_hz);

  /// Answers one message from the host (an Ack, a reply or an Error).
  Bytes handle(const xsens::Message& message);
  bool measuring() const { return measuring_; }
  /// The MTData2 message for one sample, or nothing when not measuring or no output is due.
  Bytes sample(const ImuSample& sample);
  const std::vector<Output>& outputs() const { return outputs_; }

  static constexpr std::uint32_t kDeviceId = 0x03301A2B;  ///< an MTi-30 (family 033x)
  static constexpr const char* kProductCode = "MTi-30-2A8G4";
  static constexpr std::uint8_t kFirmware[3] = {1, 1, 0};

 private:
  Bytes applyOutputConfiguration(const Bytes& requested);
  Bytes configurationReply() const;
  Bytes outputConfigurationBytes() const;

  double sample_rate_hz_;
  bool measuring_{true};  ///< an MT starts measuring after power-up unless woken into Config
  std::vector<Output> outputs_;
  std::uint16_t counter_{0};
  std::uint64_t sample_index_{0};
};

}  // namespace dyret::hw
