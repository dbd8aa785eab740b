#include "widgets/terrain_features_plot.h"

#include <qwt_legend.h>
#include <qwt_plot.h>
#include <qwt_plot_curve.h>
#include <qwt_plot_grid.h>
#include <qwt_plot_marker.h>
#include <qwt_symbol.h>

#include <QVBoxLayout>

namespace dyret {

struct TerrainFeaturesPlot::Impl {
  QwtPlot* plot{nullptr};
  QwtPlotCurve* roughness{nullptr};
  QwtPlotCurve* hardness{nullptr};
  QwtPlotMarker* mark{nullptr};
  std::size_t points{0};
};

namespace {

QwtPlotCurve* lineWithDots(QwtPlot* plot, const QString& title, QColor colour, int y_axis) {
  auto* curve = new QwtPlotCurve(title);
  curve->setPen(QPen(colour, 2));
  curve->setSymbol(
      new QwtSymbol(QwtSymbol::Ellipse, QBrush(colour), QPen(colour.darker(130)), QSize(6, 6)));
  curve->setRenderHint(QwtPlotItem::RenderAntialiased);
  curve->setYAxis(y_axis);
  curve->attach(plot);
  return curve;
}

}  // namespace

TerrainFeaturesPlot::TerrainFeaturesPlot(QWidget* parent) : QWidget(parent), impl_(new Impl) {
  auto* layout = new QVBoxLayout(this);
  layout->setContentsMargins(0, 0, 0, 0);
  impl_->plot = new QwtPlot(this);
  impl_->plot->setCanvasBackground(QColor(250, 250, 250));
  impl_->plot->enableAxis(QwtPlot::yRight);
  impl_->plot->setAxisTitle(QwtPlot::xBottom, tr("time walked (s)"));
  impl_->plot->setAxisTitle(QwtPlot::yLeft, tr("roughness (mm²)"));
  impl_->plot->setAxisTitle(QwtPlot::yRight, tr("hardness (N)"));
  impl_->plot->insertLegend(new QwtLegend, QwtPlot::TopLegend);
  auto* grid = new QwtPlotGrid;
  grid->setMajorPen(QColor(220, 220, 220), 1);
  grid->attach(impl_->plot);
  impl_->roughness =
      lineWithDots(impl_->plot, tr("roughness"), QColor(200, 90, 30), QwtPlot::yLeft);
  impl_->hardness =
      lineWithDots(impl_->plot, tr("hardness"), QColor(40, 110, 190), QwtPlot::yRight);
  impl_->mark = new QwtPlotMarker;
  impl_->mark->setLineStyle(QwtPlotMarker::VLine);
  impl_->mark->setLinePen(QColor(120, 120, 120), 1, Qt::DashLine);
  impl_->mark->attach(impl_->plot);
  impl_->mark->hide();
  layout->addWidget(impl_->plot);
}

TerrainFeaturesPlot::~TerrainFeaturesPlot() {
  delete impl_;
}

void TerrainFeaturesPlot::setFeatures(const std::vector<SensedFeatures>& features,
                                      std::optional<std::size_t> marked) {
  QVector<QPointF> roughness, hardness;
  for (const SensedFeatures& f : features) {
    roughness.push_back({f.time_s, f.roughness_mse_mm2});
    if (f.hardness > 0.0) {
      hardness.push_back({f.time_s, f.hardness});
    }
  }
  impl_->roughness->setSamples(roughness);
  impl_->hardness->setSamples(hardness);
  impl_->points = features.size();
  if (marked && *marked < features.size()) {
    impl_->mark->setXValue(features[*marked].time_s);
    impl_->mark->show();
  } else {
    impl_->mark->hide();
  }
  impl_->plot->replot();
}

std::size_t TerrainFeaturesPlot::points() const {
  return impl_->points;
}

}  // namespace dyret
