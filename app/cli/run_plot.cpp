#include <fstream>

#include "app/cli/commands.h"
#include "engine/core/error.h"
#include "engine/evo/run_report.h"
#include "engine/io/svg_plot.h"
#include "engine/raster/svg_to_png.h"

namespace dyret::cli {

namespace {

bool endsWith(const std::string& text, const std::string& suffix) {
  return text.size() >= suffix.size() &&
         text.compare(text.size() - suffix.size(), suffix.size(), suffix) == 0;
}

}  // namespace

void writeRunPlot(const RunReport& report, const std::string& path) {
  const std::string svg = runPlotSvg(report);
  if (endsWith(path, ".svg")) {
    std::ofstream out(path, std::ios::binary);
    out << svg;
    if (!out.flush()) {
      throw ConfigError("--plot: " + path + " cannot be written");
    }
    return;
  }
  if (!endsWith(path, ".png")) {
    throw ConfigError("--plot: '" + path + "' is neither FILE.svg nor FILE.png");
  }
  writeSvgAsPng(svg, path);
}

}  // namespace dyret::cli
