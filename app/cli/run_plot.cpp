#include <fstream>

#include "app/cli/commands.h"
#include "engine/core/error.h"
#include "engine/evo/run_report.h"
#include "engine/io/svg_plot.h"

#ifdef DYRET_CLI_PNG
#include <QGuiApplication>
#include <QImage>
#include <QPainter>
#include <QSvgRenderer>
#endif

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
#ifdef DYRET_CLI_PNG
  // Rasterise the SVG with Qt on the offscreen platform: no display needed.
  qputenv("QT_QPA_PLATFORM", "offscreen");
  int argc = 1;
  char name[] = "dyret-cli";
  char* argv[] = {name, nullptr};
  QGuiApplication app(argc, argv);
  QSvgRenderer renderer(QByteArray::fromStdString(svg));
  QImage image(renderer.defaultSize() * 2, QImage::Format_ARGB32);
  image.fill(Qt::white);
  QPainter painter(&image);
  renderer.render(&painter);
  painter.end();
  if (!image.save(QString::fromStdString(path), "PNG")) {
    throw ConfigError("--plot: " + path + " cannot be written");
  }
#else
  throw ConfigError(
      "--plot: PNG needs the workbench built with its GUI (DYRET_BUILD_GUI=ON); use FILE.svg");
#endif
}

}  // namespace dyret::cli
