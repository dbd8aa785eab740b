#pragma once

#include <optional>
#include <string>
#include <vector>

namespace dyret {

/// Ground properties. All values are approximations chosen to give the qualitative behaviour of
/// each surface (grip, softness, unevenness), not measurements.
struct Surface {
  std::string name{"lab-carpet"};
  double friction{1.0};                     ///< Coulomb coefficient against the rubber feet
  double contact_stiffness_n_per_m{3.0e4};  ///< softness of the contact ("hardness")
  double contact_damping_n_s_per_m{1.0e3};
  double restitution{0.0};
  double roughness_rms_m{0.0};         ///< standard deviation of the seeded heightfield; 0 = flat
  double roughness_wavelength_m{0.1};  ///< spacing of the random bumps
  bool operator==(const Surface&) const = default;
};

/// The built-in surfaces: lab-carpet, soft-carpet, concrete, ice, sand, gravel, garage-concrete,
/// winter-footpath, grass.
const std::vector<Surface>& surfacePresets();
std::optional<Surface> findSurfacePreset(const std::string& name);
/// The presets' names, comma-separated (for messages).
std::string surfacePresetNames();

}  // namespace dyret
