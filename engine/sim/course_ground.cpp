#include "engine/sim/course_ground.h"

#include <algorithm>
#include <cmath>
#include <functional>
#include <set>

#include "engine/core/angles.h"

namespace dyret {

namespace {

std::uint64_t splitmix64(std::uint64_t x) {
  x += 0x9e3779b97f4a7c15ULL;
  x = (x ^ (x >> 30)) * 0xbf58476d1ce4e5b9ULL;
  x = (x ^ (x >> 27)) * 0x94d049bb133111ebULL;
  return x ^ (x >> 31);
}

/// A standard normal value for lattice point (i, j), from the seed and the point alone.
double latticeNormal(std::uint64_t seed, std::int64_t i, std::int64_t j) {
  const std::uint64_t a =
      splitmix64(seed ^ splitmix64(static_cast<std::uint64_t>(i) ^
                                   splitmix64(static_cast<std::uint64_t>(j) + 0x5bd1e995ULL)));
  const std::uint64_t b = splitmix64(a);
  const double u1 = (static_cast<double>(a >> 11) + 0.5) * 0x1.0p-53;
  const double u2 = static_cast<double>(b >> 11) * 0x1.0p-53;
  return std::sqrt(-2.0 * std::log(u1)) * std::cos(2.0 * kPi * u2);
}

/// Smooth random bumps of one surface in the course frame: value noise on a lattice one
/// wavelength apart with cosine interpolation, scaled so that its standard deviation is about
/// the surface's rms (interpolating independent values keeps 0.75 of their spread).
class SurfaceBumps {
 public:
  SurfaceBumps(const Surface& surface, std::uint64_t seed)
      : rms_(surface.roughness_rms_m),
        wavelength_(surface.roughness_wavelength_m),
        seed_(seed ^ std::hash<std::string>{}(surface.name)) {}

  double at(double x_m, double y_m) const {
    const double u = x_m / wavelength_;
    const double v = y_m / wavelength_;
    const double iu = std::floor(u);
    const double iv = std::floor(v);
    const auto smooth = [](double t) { return 0.5 - 0.5 * std::cos(kPi * t); };
    const double fu = smooth(u - iu);
    const double fv = smooth(v - iv);
    const auto n = [&](double a, double b) {
      return latticeNormal(seed_, static_cast<std::int64_t>(a), static_cast<std::int64_t>(b));
    };
    const double h = (1 - fv) * ((1 - fu) * n(iu, iv) + fu * n(iu + 1, iv)) +
                     fv * ((1 - fu) * n(iu, iv + 1) + fu * n(iu + 1, iv + 1));
    return h * rms_ / 0.75;
  }

 private:
  double rms_;
  double wavelength_;
  std::uint64_t seed_;
};

/// Sample indices where the ground may change surface, sorted, from 0 to `count - 1`.
std::vector<int> boundaries(const std::vector<double>& positions_m, double origin_m,
                            double spacing_m, int count) {
  std::set<int> cuts{0, count - 1};
  for (double p : positions_m) {
    const int k = static_cast<int>(std::lround((p - origin_m) / spacing_m));
    if (k > 0 && k < count - 1) {
      cuts.insert(k);
    }
  }
  return {cuts.begin(), cuts.end()};
}

/// The interval [cuts[k], cuts[k + 1]) holding sample `i` (the last interval holds its end).
int intervalOf(const std::vector<int>& cuts, int i) {
  const auto it = std::upper_bound(cuts.begin(), cuts.end(), i);
  const int k = static_cast<int>(it - cuts.begin()) - 1;
  return std::clamp(k, 0, static_cast<int>(cuts.size()) - 2);
}

}  // namespace

double CourseGround::heightAt(double x_m, double y_m) const {
  const double u = std::clamp((x_m - origin_x_m) / spacing_m, 0.0, columns - 1.001);
  const double v = std::clamp((y_m - origin_y_m) / spacing_m, 0.0, rows - 1.001);
  const int i = static_cast<int>(u);
  const int j = static_cast<int>(v);
  const double fu = u - i;
  const double fv = v - j;
  return (1 - fv) * ((1 - fu) * heightSample(i, j) + fu * heightSample(i + 1, j)) +
         fv * ((1 - fu) * heightSample(i, j + 1) + fu * heightSample(i + 1, j + 1));
}

const GroundPatch& CourseGround::patchAt(double x_m, double y_m) const {
  const double x = std::clamp(x_m, origin_x_m, origin_x_m + (columns - 1) * spacing_m);
  const double y = std::clamp(y_m, origin_y_m, origin_y_m + (rows - 1) * spacing_m);
  for (const GroundPatch& patch : patches) {
    if (x >= patch.x_min_m && x <= patch.x_max_m && y >= patch.y_min_m && y <= patch.y_max_m) {
      return patch;
    }
  }
  return patches.back();
}

std::shared_ptr<const CourseGround> makeCourseGround(const Course& course, double start_m,
                                                     std::uint64_t seed,
                                                     const GroundWindow& window) {
  auto ground = std::make_shared<CourseGround>();
  const std::vector<Surface> surfaces = course.surfaces();
  ground->spacing_m = 0.05;
  for (const Surface& s : surfaces) {
    if (s.roughness_rms_m > 0.0) {
      ground->spacing_m =
          std::min(ground->spacing_m, std::clamp(s.roughness_wavelength_m / 4.0, 0.01, 0.05));
    }
  }
  const double spacing = ground->spacing_m;
  // The samples lie on the course's own grid (multiples of the spacing along it), so grounds
  // made at different places along the course share their samples.
  ground->origin_x_m = std::floor(window.x_min_m / spacing) * spacing;
  const double first_row_on_course_m = std::floor((window.y_min_m + start_m) / spacing) * spacing;
  ground->origin_y_m = first_row_on_course_m - start_m;
  ground->columns =
      static_cast<int>(std::ceil((window.x_max_m - ground->origin_x_m) / spacing - 1e-9)) + 1;
  ground->rows =
      static_cast<int>(std::ceil((window.y_max_m - ground->origin_y_m) / spacing - 1e-9)) + 1;

  // Where the surface may change: box edges across, strip ends and box edges along.
  std::vector<double> xs;
  std::vector<double> ys;
  double end = 0.0;
  for (std::size_t i = 0; i + 1 < course.strips.size(); ++i) {
    end += course.strips[i].length_m;
    ys.push_back(end - start_m);
  }
  for (const CourseBox& box : course.boxes) {
    xs.insert(xs.end(), {box.x_min_m, box.x_max_m});
    ys.insert(ys.end(), {box.y_min_m - start_m, box.y_max_m - start_m});
  }
  const std::vector<int> column_cuts = boundaries(xs, ground->origin_x_m, spacing, ground->columns);
  const std::vector<int> row_cuts = boundaries(ys, ground->origin_y_m, spacing, ground->rows);
  const int cells_x = static_cast<int>(column_cuts.size()) - 1;
  const int cells_y = static_cast<int>(row_cuts.size()) - 1;
  const auto worldX = [&](double column) { return ground->origin_x_m + column * spacing; };
  const auto worldY = [&](double row) { return ground->origin_y_m + row * spacing; };
  for (int cy = 0; cy < cells_y; ++cy) {
    for (int cx = 0; cx < cells_x; ++cx) {
      GroundPatch patch;
      patch.first_column = column_cuts[cx];
      patch.last_column = column_cuts[cx + 1];
      patch.first_row = row_cuts[cy];
      patch.last_row = row_cuts[cy + 1];
      patch.x_min_m = worldX(patch.first_column);
      patch.x_max_m = worldX(patch.last_column);
      patch.y_min_m = worldY(patch.first_row);
      patch.y_max_m = worldY(patch.last_row);
      patch.surface = course.surfaceAt(0.5 * (patch.x_min_m + patch.x_max_m),
                                       0.5 * (patch.y_min_m + patch.y_max_m) + start_m);
      ground->patches.push_back(patch);
    }
  }
  const auto cell = [&](int cx, int cy) -> const GroundPatch* {
    if (cx < 0 || cy < 0 || cx >= cells_x || cy >= cells_y) {
      return nullptr;
    }
    return &ground->patches[static_cast<std::size_t>(cy) * cells_x + cx];
  };

  std::vector<SurfaceBumps> bumps;
  for (const GroundPatch& patch : ground->patches) {
    bumps.emplace_back(patch.surface, seed);
  }
  auto heights = std::make_shared<std::vector<float>>(
      static_cast<std::size_t>(ground->columns) * ground->rows, 0.0F);
  for (int j = 0; j < ground->rows; ++j) {
    const int cy = intervalOf(row_cuts, j);
    for (int i = 0; i < ground->columns; ++i) {
      const int cx = intervalOf(column_cuts, i);
      const std::size_t index = static_cast<std::size_t>(cy) * cells_x + cx;
      const GroundPatch& here = ground->patches[index];
      if (here.surface.roughness_rms_m <= 0.0) {
        continue;
      }
      // Flatten towards each side where another surface begins.
      double distance = 1e9;
      const auto side = [&](const GroundPatch* other, double d) {
        if (other != nullptr && !(other->surface == here.surface)) {
          distance = std::min(distance, d);
        }
      };
      side(cell(cx - 1, cy), (i - here.first_column) * spacing);
      side(cell(cx + 1, cy), (here.last_column - i) * spacing);
      side(cell(cx, cy - 1), (j - here.first_row) * spacing);
      side(cell(cx, cy + 1), (here.last_row - j) * spacing);
      const double taper =
          course.transition_m > 0.0 ? std::min(1.0, distance / course.transition_m) : 1.0;
      const double x = worldX(i);
      const double y = first_row_on_course_m + j * spacing;  // on the course
      (*heights)[static_cast<std::size_t>(j) * ground->columns + i] =
          static_cast<float>(taper * bumps[index].at(x, y));
    }
  }
  const auto [lo, hi] = std::minmax_element(heights->begin(), heights->end());
  ground->min_height_m = *lo;
  ground->max_height_m = *hi;
  ground->heights_m = std::move(heights);
  return ground;
}

}  // namespace dyret
