#pragma once

#include <cstdint>
#include <memory>
#include <vector>

namespace dyret {

/// A square grid of ground heights around the origin, from a seed: smooth random bumps with a
/// given standard deviation and wavelength (value noise with cosine interpolation).
struct Heightfield {
  int samples_per_side{0};
  double spacing_m{0.0};
  std::vector<float> heights_m;  ///< row-major, x fastest
  float min_height_m{0.0F};
  float max_height_m{0.0F};
};

Heightfield makeHeightfield(double size_m, double spacing_m, double rms_m, double wavelength_m,
                            std::uint64_t seed);

/// makeHeightfield's field for these arguments, made once and shared: every world on the same
/// ground (each evaluation, each time the emulator stands the robot up) reuses it instead of
/// spending tens of milliseconds on it again. The last few grounds are kept; thread-safe.
std::shared_ptr<const Heightfield> sharedHeightfield(double size_m, double spacing_m, double rms_m,
                                                     double wavelength_m, std::uint64_t seed);

}  // namespace dyret
