#include "engine/sim/terrain.h"

#include <algorithm>
#include <cmath>
#include <mutex>
#include <random>
#include <tuple>

#include "engine/core/angles.h"

namespace dyret {

Heightfield makeHeightfield(double size_m, double spacing_m, double rms_m, double wavelength_m,
                            std::uint64_t seed) {
  Heightfield field;
  field.spacing_m = spacing_m;
  field.samples_per_side = static_cast<int>(std::ceil(size_m / spacing_m)) + 1;
  const int n = field.samples_per_side;

  // Random values on a coarse lattice, one per wavelength, interpolated smoothly.
  const int lattice = static_cast<int>(std::ceil(size_m / wavelength_m)) + 2;
  std::mt19937_64 rng(seed);
  std::normal_distribution<double> normal(0.0, 1.0);
  std::vector<double> coarse(static_cast<std::size_t>(lattice) * lattice);
  for (double& value : coarse) {
    value = normal(rng);
  }
  const auto smooth = [](double t) { return 0.5 - 0.5 * std::cos(kPi * t); };
  field.heights_m.resize(static_cast<std::size_t>(n) * n);
  double sum = 0.0;
  double sum_sq = 0.0;
  for (int j = 0; j < n; ++j) {
    for (int i = 0; i < n; ++i) {
      const double u = i * spacing_m / wavelength_m;
      const double v = j * spacing_m / wavelength_m;
      const int iu = static_cast<int>(u);
      const int iv = static_cast<int>(v);
      const double fu = smooth(u - iu);
      const double fv = smooth(v - iv);
      const auto at = [&](int a, int b) {
        return coarse[static_cast<std::size_t>(b) * lattice + a];
      };
      const double h = (1 - fv) * ((1 - fu) * at(iu, iv) + fu * at(iu + 1, iv)) +
                       fv * ((1 - fu) * at(iu, iv + 1) + fu * at(iu + 1, iv + 1));
      field.heights_m[static_cast<std::size_t>(j) * n + i] = static_cast<float>(h);
      sum += h;
      sum_sq += h * h;
    }
  }
  // Zero mean, the requested standard deviation.
  const double count = static_cast<double>(field.heights_m.size());
  const double mean = sum / count;
  const double sd = std::sqrt(std::max(sum_sq / count - mean * mean, 1e-12));
  for (float& h : field.heights_m) {
    h = static_cast<float>((h - mean) / sd * rms_m);
  }
  const auto [lo, hi] = std::minmax_element(field.heights_m.begin(), field.heights_m.end());
  field.min_height_m = *lo;
  field.max_height_m = *hi;
  return field;
}

std::shared_ptr<const Heightfield> sharedHeightfield(double size_m, double spacing_m, double rms_m,
                                                     double wavelength_m, std::uint64_t seed) {
  using Key = std::tuple<double, double, double, double, std::uint64_t>;
  static std::mutex mutex;
  static std::vector<std::pair<Key, std::shared_ptr<const Heightfield>>> recent;  // newest last
  constexpr std::size_t kKept = 4;
  const Key key{size_m, spacing_m, rms_m, wavelength_m, seed};
  std::lock_guard<std::mutex> lock(mutex);
  for (auto it = recent.begin(); it != recent.end(); ++it) {
    if (it->first == key) {
      auto found = *it;
      recent.erase(it);
      recent.push_back(found);
      return found.second;
    }
  }
  auto field = std::make_shared<const Heightfield>(
      makeHeightfield(size_m, spacing_m, rms_m, wavelength_m, seed));
  recent.emplace_back(key, field);
  if (recent.size() > kKept)
    recent.erase(recent.begin());
  return field;
}

}  // namespace dyret
