#include "engine/sim/surface.h"

namespace dyret {

const std::vector<Surface>& surfacePresets() {
  // name, friction, stiffness, damping, restitution, roughness rms, wavelength
  static const std::vector<Surface> kPresets = {
      {"lab-carpet", 1.0, 3.0e4, 1.0e3, 0.0, 0.0, 0.1},
      {"soft-carpet", 0.9, 8.0e3, 6.0e2, 0.0, 0.0, 0.1},
      {"concrete", 0.9, 1.0e6, 5.0e3, 0.05, 0.001, 0.05},
      {"ice", 0.1, 1.0e6, 5.0e3, 0.05, 0.0, 0.1},
      {"sand", 0.6, 5.0e3, 2.0e3, 0.0, 0.006, 0.2},
      {"gravel", 0.7, 3.0e4, 1.5e3, 0.0, 0.012, 0.06},
      // The P2 field cells (first guesses, to be calibrated): smooth garage concrete, much less
      // grip than the lab carpet; a winter footpath of compacted snow, ice and gravel.
      {"garage-concrete", 0.45, 1.0e6, 5.0e3, 0.05, 0.0005, 0.05},
      {"winter-footpath", 0.3, 5.0e4, 2.0e3, 0.0, 0.01, 0.08},
      // Grass-like soft ground: softer than sand, bumpier than gravel's bumps are wide.
      {"grass", 0.8, 4.0e3, 1.2e3, 0.0, 0.008, 0.25},
  };
  return kPresets;
}

std::string surfacePresetNames() {
  std::string names;
  for (const Surface& s : surfacePresets()) {
    names += (names.empty() ? "" : ", ") + s.name;
  }
  return names;
}

std::optional<Surface> findSurfacePreset(const std::string& name) {
  for (const Surface& surface : surfacePresets()) {
    if (surface.name == name) {
      return surface;
    }
  }
  return std::nullopt;
}

}  // namespace dyret
