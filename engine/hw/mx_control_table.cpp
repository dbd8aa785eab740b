#include "engine/hw/mx_control_table.h"

#include <algorithm>
#include <cmath>
#include <numbers>

namespace dyret::hw::mx {

std::int32_t angleToRaw(double angle_rad) {
  const double wrapped = std::remainder(angle_rad, 2.0 * std::numbers::pi);
  return std::int32_t(std::lround(wrapped / (2.0 * std::numbers::pi) * 4095.0 + 2048.0));
}

double rawToAngle(std::int32_t raw) {
  const std::int32_t r = ((raw % 4095) + 4095) % 4095;
  return (double(r) - 2048.0) / 2048.0 * std::numbers::pi;
}

bool decodeStateBlock(const Bytes& d, ServoState& out) {
  if (d.size() != kStateBlockLength) {
    return false;
  }
  out.pwm_fraction = double(std::int16_t(le16(&d[0]))) / 885.0;
  out.current_a = double(std::int16_t(le16(&d[2]))) * kCurrentUnitA;
  out.velocity_rad_per_s = double(std::int32_t(le32(&d[4]))) * kVelocityUnitRadPerS;
  out.position_raw = std::int32_t(le32(&d[8]));
  out.position_rad = rawToAngle(out.position_raw);
  out.voltage_v = double(le16(&d[20])) * 0.1;
  out.temperature_c = double(d[22]);
  return true;
}

}  // namespace dyret::hw::mx
