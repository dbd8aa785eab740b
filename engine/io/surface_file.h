#pragma once

#include <filesystem>
#include <string>

#include "engine/sim/surface.h"

namespace dyret {

inline constexpr const char* kSurfaceFormatVersion = "dyret-surface/1";

/// Reads a surface file:
///   format: dyret-surface/1
///   name: wet-grass
///   friction: 0.5                      # 0.01..3
///   contact_stiffness_n_per_m: 2.0e4   # 1e2..1e8
///   contact_damping_n_s_per_m: 800     # 0..1e6
///   restitution: 0                     # 0..1 (optional, 0)
///   roughness_rms_m: 0.004             # 0..0.05 (optional, 0)
///   roughness_wavelength_m: 0.1        # 0.02..2 (optional, 0.1)
/// @throws ConfigError "<file>:<line>: <key>: <reason>"
Surface parseSurfaceFile(const std::string& text, const std::string& source);
Surface loadSurfaceFile(const std::filesystem::path& path);

/// A preset name or the path of a surface file. @throws ConfigError naming the option.
Surface resolveSurface(const std::string& name_or_path,
                       const std::string& option_name = "--surface");

}  // namespace dyret
