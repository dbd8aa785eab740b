#include "engine/io/svg_plot.h"

#include <algorithm>
#include <cmath>
#include <iterator>
#include <sstream>

#include "engine/core/format.h"

namespace dyret {

namespace {

struct Axis {
  double lo{0.0};
  double hi{1.0};
  void fit(double v) {
    lo = std::min(lo, v);
    hi = std::max(hi, v);
  }
  void pad() {
    if (hi - lo < 1e-12) {
      hi = lo + 1.0;
    }
    const double margin = 0.05 * (hi - lo);
    lo -= margin;
    hi += margin;
  }
};

struct Panel {
  double x, y, width, height;
  Axis ax, ay;
  double px(double v) const { return x + (v - ax.lo) / (ax.hi - ax.lo) * width; }
  double py(double v) const { return y + height - (v - ay.lo) / (ay.hi - ay.lo) * height; }
};

std::string escape(const std::string& text) {
  std::string out;
  for (char c : text) {
    switch (c) {
      case '<':
        out += "&lt;";
        break;
      case '>':
        out += "&gt;";
        break;
      case '&':
        out += "&amp;";
        break;
      default:
        out += c;
    }
  }
  return out;
}

void frame(std::ostringstream& svg, const Panel& p, const std::string& title,
           const std::string& xlabel, const std::string& ylabel) {
  svg << "<rect x='" << p.x << "' y='" << p.y << "' width='" << p.width << "' height='" << p.height
      << "' fill='white' stroke='#444'/>\n";
  for (int i = 0; i <= 4; ++i) {
    const double vx = p.ax.lo + (p.ax.hi - p.ax.lo) * i / 4;
    const double vy = p.ay.lo + (p.ay.hi - p.ay.lo) * i / 4;
    svg << "<line x1='" << p.px(vx) << "' y1='" << p.y << "' x2='" << p.px(vx) << "' y2='"
        << p.y + p.height << "' stroke='#eee'/>\n";
    svg << "<line x1='" << p.x << "' y1='" << p.py(vy) << "' x2='" << p.x + p.width << "' y2='"
        << p.py(vy) << "' stroke='#eee'/>\n";
    svg << "<text x='" << p.px(vx) << "' y='" << p.y + p.height + 16
        << "' font-size='11' text-anchor='middle'>" << formatFixed(vx, 2) << "</text>\n";
    svg << "<text x='" << p.x - 6 << "' y='" << p.py(vy) + 4
        << "' font-size='11' text-anchor='end'>" << formatFixed(vy, 2) << "</text>\n";
  }
  svg << "<text x='" << p.x + p.width / 2 << "' y='" << p.y - 10
      << "' font-size='14' text-anchor='middle'>" << escape(title) << "</text>\n";
  svg << "<text x='" << p.x + p.width / 2 << "' y='" << p.y + p.height + 34
      << "' font-size='12' text-anchor='middle'>" << escape(xlabel) << "</text>\n";
  svg << "<text transform='translate(" << p.x - 48 << "," << p.y + p.height / 2
      << ") rotate(-90)' font-size='12' "
      << "text-anchor='middle'>" << escape(ylabel) << "</text>\n";
}

}  // namespace

std::string runPlotSvg(const RunReport& r) {
  std::ostringstream svg;
  const double w = 1000, h = 460;
  svg << "<?xml version='1.0' encoding='UTF-8'?>\n<svg xmlns='http://www.w3.org/2000/svg' width='"
      << w << "' height='" << h << "' viewBox='0 0 " << w << " " << h
      << "' font-family='sans-serif'>\n";
  svg << "<rect x='0' y='0' width='" << w << "' height='" << h << "' fill='#fafafa'/>\n";

  // Front panel: objective 0 against objective 1 (or against itself for one objective).
  const std::size_t kx = 0;
  const std::size_t ky = r.objectives.size() > 1 ? 1 : 0;
  Panel front{80, 50, 380, 330, {}, {}};
  bool first = true;
  for (const auto& e : r.evaluations) {
    if (first) {
      front.ax = {e.objectives[kx], e.objectives[kx]};
      front.ay = {e.objectives[ky], e.objectives[ky]};
      first = false;
    }
    front.ax.fit(e.objectives[kx]);
    front.ay.fit(e.objectives[ky]);
  }
  front.ax.pad();
  front.ay.pad();
  const std::string xname = r.objectives.empty() ? "" : r.objectives[kx].name;
  const std::string yname = r.objectives.empty() ? "" : r.objectives[ky].name;
  frame(svg, front, "Evaluations and front", xname, yname);
  for (const auto& e : r.evaluations) {
    svg << "<circle cx='" << front.px(e.objectives[kx]) << "' cy='" << front.py(e.objectives[ky])
        << "' r='2.5' fill='#999' fill-opacity='0.5'/>\n";
  }
  if (!r.generations.empty()) {
    for (const auto& ind : r.generations.back().population) {
      if (ind.objectives.size() > ky) {
        svg << "<circle cx='" << front.px(ind.objectives[kx]) << "' cy='"
            << front.py(ind.objectives[ky]) << "' r='4' fill='#2060c0'/>\n";
      }
    }
  }
  for (const auto& ind : r.front) {
    svg << "<circle cx='" << front.px(ind.objectives[kx]) << "' cy='"
        << front.py(ind.objectives[ky])
        << "' r='5' fill='none' stroke='#d02020' stroke-width='2'/>\n";
  }

  // Hypervolume panel.
  Panel hv{560, 50, 380, 330, {0, 1}, {0, 1}};
  for (const auto& g : r.generations) {
    hv.ax.fit(double(g.evaluations));
    hv.ay.fit(g.hypervolume);
  }
  hv.ax.pad();
  hv.ay.pad();
  frame(svg, hv, "Hypervolume of all evaluations", "evaluations", "hypervolume");
  std::string points;
  for (const auto& g : r.generations) {
    points += formatFixed(hv.px(double(g.evaluations)), 2) + "," +
              formatFixed(hv.py(g.hypervolume), 2) + " ";
  }
  svg << "<polyline points='" << points << "' fill='none' stroke='#2060c0' stroke-width='2'/>\n";
  for (const auto& g : r.generations) {
    svg << "<circle cx='" << hv.px(double(g.evaluations)) << "' cy='" << hv.py(g.hypervolume)
        << "' r='3' fill='#2060c0'/>\n";
  }
  svg << "<text x='" << w / 2 << "' y='" << h - 12
      << "' font-size='12' text-anchor='middle' fill='#555'>" << escape(r.path) << ": "
      << r.evaluations.size() << " evaluations, final hypervolume "
      << formatFixed(r.final_hypervolume, 4) << "</text>\n";
  svg << "</svg>\n";
  return svg.str();
}

namespace {

const char* const kSeriesColours[] = {"#2060c0", "#d02020", "#20a040", "#e08000", "#8040c0",
                                      "#00a0a0", "#a06020", "#c04080", "#606060", "#80a000"};

}  // namespace

std::string linePlotSvg(const LinePlot& plot) {
  std::ostringstream svg;
  const double w = 900, h = 520;
  svg << "<?xml version='1.0' encoding='UTF-8'?>\n<svg xmlns='http://www.w3.org/2000/svg' width='"
      << w << "' height='" << h << "' viewBox='0 0 " << w << " " << h
      << "' font-family='sans-serif'>\n";
  svg << "<rect x='0' y='0' width='" << w << "' height='" << h << "' fill='#fafafa'/>\n";
  Panel panel{100, 50, 560, 400, {}, {}};
  bool first = true;
  const auto fit = [&](double x, double y) {
    if (!std::isfinite(x) || !std::isfinite(y)) {
      return;
    }
    if (first) {
      panel.ax = {x, x};
      panel.ay = {y, y};
      first = false;
    }
    panel.ax.fit(x);
    panel.ay.fit(y);
  };
  for (const auto& s : plot.series) {
    for (std::size_t i = 0; i < s.x.size() && i < s.y.size(); ++i) {
      fit(s.x[i], s.y[i]);
      if (i < s.lo.size() && i < s.hi.size()) {
        fit(s.x[i], s.lo[i]);
        fit(s.x[i], s.hi[i]);
      }
    }
  }
  for (std::size_t k = 0; k < plot.y_tick_names.size(); ++k) {
    fit(panel.ax.lo, double(k));
  }
  for (std::size_t k = 0; k < plot.x_tick_names.size(); ++k) {
    fit(double(k), panel.ay.lo);
  }
  panel.ax.pad();
  panel.ay.pad();
  frame(svg, panel, plot.title, plot.x_label, plot.y_label);
  if (!plot.x_tick_names.empty()) {
    svg << "<rect x='" << panel.x - 30 << "' y='" << panel.y + panel.height + 2 << "' width='"
        << panel.width + 60 << "' height='18' fill='#fafafa'/>\n";
    for (std::size_t k = 0; k < plot.x_tick_names.size(); ++k) {
      svg << "<text x='" << panel.px(double(k)) << "' y='" << panel.y + panel.height + 16
          << "' font-size='10' text-anchor='middle'>" << escape(plot.x_tick_names[k])
          << "</text>\n";
    }
  }
  if (!plot.y_tick_names.empty()) {
    svg << "<rect x='" << panel.x - 90 << "' y='" << panel.y - 4 << "' width='88' height='"
        << panel.height + 8 << "' fill='#fafafa'/>\n";
    for (std::size_t k = 0; k < plot.y_tick_names.size(); ++k) {
      svg << "<text x='" << panel.x - 6 << "' y='" << panel.py(double(k)) + 4
          << "' font-size='11' text-anchor='end'>" << escape(plot.y_tick_names[k]) << "</text>\n";
    }
  }
  for (std::size_t k = 0; k < plot.series.size(); ++k) {
    const PlotSeries& s = plot.series[k];
    const char* colour = kSeriesColours[k % std::size(kSeriesColours)];
    const std::size_t n = std::min(s.x.size(), s.y.size());
    if (s.lo.size() >= n && s.hi.size() >= n && n > 0) {
      std::string band;
      for (std::size_t i = 0; i < n; ++i) {
        band += formatFixed(panel.px(s.x[i]), 2) + "," + formatFixed(panel.py(s.hi[i]), 2) + " ";
      }
      for (std::size_t i = n; i-- > 0;) {
        band += formatFixed(panel.px(s.x[i]), 2) + "," + formatFixed(panel.py(s.lo[i]), 2) + " ";
      }
      svg << "<polygon points='" << band << "' fill='" << colour
          << "' fill-opacity='0.18' stroke='none'/>\n";
    }
    if (!plot.markers_only) {
      std::string points;
      for (std::size_t i = 0; i < n; ++i) {
        points += formatFixed(panel.px(s.x[i]), 2) + "," + formatFixed(panel.py(s.y[i]), 2) + " ";
      }
      svg << "<polyline points='" << points << "' fill='none' stroke='" << colour
          << "' stroke-width='2'/>\n";
    }
    for (std::size_t i = 0; i < n; ++i) {
      svg << "<circle cx='" << panel.px(s.x[i]) << "' cy='" << panel.py(s.y[i]) << "' r='"
          << (plot.markers_only ? 3.5 : 2.5) << "' fill='" << colour
          << (plot.markers_only ? "' fill-opacity='0.6" : "") << "'/>\n";
    }
    // Legend, right of the panel.
    const double ly = panel.y + 14 + 20 * double(k);
    svg << "<rect x='" << panel.x + panel.width + 20 << "' y='" << ly - 9
        << "' width='14' height='10' fill='" << colour << "'/>\n";
    svg << "<text x='" << panel.x + panel.width + 40 << "' y='" << ly << "' font-size='12'>"
        << escape(s.name) << "</text>\n";
  }
  svg << "</svg>\n";
  return svg.str();
}

}  // namespace dyret
