// A digest of every field of an evaluation result, bit for bit, so a test can say "the same
// result as before" for a whole table of evaluations without printing or storing them.
#pragma once

#include <cstdint>
#include <cstring>
#include <string>

#include "engine/eval/evaluation.h"

namespace dyret::test {

class Digest {
 public:
  void add(const void* data, std::size_t size) {
    const auto* bytes = static_cast<const unsigned char*>(data);
    for (std::size_t i = 0; i < size; ++i) {
      value_ = (value_ ^ bytes[i]) * 1099511628211ULL;  // FNV-1a
    }
  }
  template <typename T>
  void add(const T& value) {
    add(&value, sizeof value);
  }
  void add(const std::string& text) {
    add(text.size());
    add(text.data(), text.size());
  }
  std::uint64_t value() const { return value_; }

 private:
  std::uint64_t value_{14695981039346656037ULL};
};

/// Everything but the wall-clock time.
inline std::uint64_t digestOf(const EvaluationResult& r) {
  Digest d;
  d.add(r.status);
  d.add(r.reason);
  d.add(r.ended_by);
  d.add(r.speed_m_per_min);
  d.add(r.stability);
  d.add(r.cost_of_transport.has_value());
  d.add(r.cost_of_transport.value_or(0.0));
  d.add(r.distance_m);
  d.add(r.duration_s);
  d.add(r.energy_j);
  d.add(r.max_tilt_rad);
  d.add(r.sim_steps);
  d.add(r.walks.size());
  for (const WalkMeasurement& w : r.walks) {
    d.add(w.direction);
    d.add(w.ended_by);
    d.add(w.distance_m);
    d.add(w.duration_s);
    d.add(w.speed_m_per_min);
    d.add(w.stability);
    d.add(w.energy_j);
    d.add(w.max_tilt_rad);
    d.add(w.imu_samples);
  }
  d.add(r.samples.size());
  for (const SensorSample& s : r.samples) {
    d.add(&s, sizeof s);
  }
  return d.value();
}

}  // namespace dyret::test
