// engine/raster: SVG to PNG with librsvg and cairo (loaded when the first PNG is drawn), so the
// headless commands draw PNG plots without a GUI stack; the only user of those libraries.
// Depends on core/.
#pragma once

#include <filesystem>
#include <string>

namespace dyret {

/// Renders an SVG document to a PNG file on a white background, `scale` times its own size.
/// @throws ConfigError naming the file when the SVG cannot be read or the PNG cannot be written
void writeSvgAsPng(const std::string& svg, const std::filesystem::path& png, double scale = 2.0);

}  // namespace dyret
