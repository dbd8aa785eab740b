#pragma once

#include <cmath>
#include <cstdint>
#include <random>
#include <sstream>
#include <string>

namespace dyret {

/// The evolution's random numbers: a 64-bit Mersenne Twister with its own uniform and normal
/// transforms (no hidden state in distribution objects), so the whole state is the engine's
/// text and a resumed run draws exactly the same numbers.
class EvolutionRandom {
 public:
  explicit EvolutionRandom(std::uint64_t seed = 1) : engine_(seed) {}

  /// Uniform in [0, 1).
  double uniform() { return static_cast<double>(engine_() >> 11) * 0x1.0p-53; }
  /// Standard normal (Box-Muller, one value per call).
  double normal() {
    const double u1 = 1.0 - uniform();  // (0, 1]
    const double u2 = uniform();
    return std::sqrt(-2.0 * std::log(u1)) * std::cos(6.283185307179586 * u2);
  }
  /// Uniform integer in [0, n).
  std::size_t below(std::size_t n) {
    return static_cast<std::size_t>(uniform() * static_cast<double>(n));
  }

  std::string saveState() const {
    std::ostringstream out;
    out << engine_;
    return out.str();
  }
  /// @return false when the text is not a saved state.
  bool restoreState(const std::string& text) {
    std::istringstream in(text);
    std::mt19937_64 engine;
    in >> engine;
    if (in.fail()) {
      return false;
    }
    engine_ = engine;
    return true;
  }

 private:
  std::mt19937_64 engine_;
};

}  // namespace dyret
