#include "widgets/pareto_plot.h"

#include <qwt_legend.h>
#include <qwt_plot.h>
#include <qwt_plot_canvas.h>
#include <qwt_plot_curve.h>
#include <qwt_plot_grid.h>
#include <qwt_plot_renderer.h>
#include <qwt_symbol.h>

#include <QComboBox>
#include <QEvent>
#include <QHBoxLayout>
#include <QLabel>
#include <QMouseEvent>
#include <QTabWidget>
#include <QToolTip>
#include <QVBoxLayout>
#include <algorithm>
#include <cmath>

namespace dyret {

struct ParetoPlot::Impl {
  QwtPlot* front_plot{nullptr};
  QwtPlot* hv_plot{nullptr};
  QwtPlotCurve* all{nullptr};
  QwtPlotCurve* population{nullptr};
  QwtPlotCurve* front{nullptr};
  QwtPlotCurve* hypervolume{nullptr};
  QwtPlot* gene_plot{nullptr};
  QwtPlotCurve* gene_values{nullptr};
  QwtPlotCurve* gene_medians{nullptr};
  QComboBox* gene{nullptr};
  QComboBox* x_axis{nullptr};
  QComboBox* y_axis{nullptr};
  PlotData report;
  int kx{0};
  int ky{1};

  static QwtPlotCurve* scatter(QwtPlot* plot, const QString& title, QColor colour, int size,
                               bool filled) {
    auto* curve = new QwtPlotCurve(title);
    curve->setStyle(QwtPlotCurve::NoCurve);
    curve->setSymbol(new QwtSymbol(
        QwtSymbol::Ellipse, filled ? QBrush(colour) : QBrush(Qt::NoBrush),
        QPen(filled ? colour.darker(130) : colour, filled ? 1 : 2), QSize(size, size)));
    curve->setRenderHint(QwtPlotItem::RenderAntialiased);
    curve->attach(plot);
    return curve;
  }

  void redraw() {
    QVector<QPointF> all_points, population_points, front_points, hv_points;
    const auto value = [](const PlotPoint& ind, int k) {
      return k < static_cast<int>(ind.values.size()) ? ind.values[k] : 0.0;
    };
    for (const auto& e : report.evaluations) {
      all_points.push_back({value(e, kx), value(e, ky)});
    }
    for (const auto& ind : report.population) {
      population_points.push_back({value(ind, kx), value(ind, ky)});
    }
    for (const auto& ind : report.front) {
      front_points.push_back({value(ind, kx), value(ind, ky)});
    }
    for (const auto& [evaluations, hv] : report.hypervolume) {
      hv_points.push_back({evaluations, hv});
    }
    // Gene values of each generation's population as a strip plot, medians joined.
    QVector<QPointF> gene_points, median_points;
    const int g = gene->currentIndex();
    for (std::size_t generation = 0; generation < report.population_genes.size(); ++generation) {
      std::vector<double> values;
      const auto& members = report.population_genes[generation];
      for (std::size_t m = 0; m < members.size(); ++m) {
        if (g >= 0 && g < static_cast<int>(members[m].size())) {
          const double jitter =
              members.size() > 1 ? 0.3 * (double(m) / (members.size() - 1) - 0.5) : 0.0;
          gene_points.push_back({double(generation) + jitter, members[m][g]});
          values.push_back(members[m][g]);
        }
      }
      if (!values.empty()) {
        std::sort(values.begin(), values.end());
        median_points.push_back({double(generation), values[values.size() / 2]});
      }
    }
    gene_values->setSamples(gene_points);
    gene_medians->setSamples(median_points);
    gene_plot->replot();
    all->setSamples(all_points);
    population->setSamples(population_points);
    front->setSamples(front_points);
    hypervolume->setSamples(hv_points);
    // The population's colour tells its generation: blue early, red late.
    const double t = report.generations_planned > 1
                         ? double(report.generations_done) / report.generations_planned
                         : 1.0;
    const QColor colour = QColor::fromHsvF(0.62 * (1.0 - std::clamp(t, 0.0, 1.0)), 0.8, 0.85);
    population->setSymbol(
        new QwtSymbol(QwtSymbol::Ellipse, QBrush(colour), QPen(colour.darker(130)), QSize(9, 9)));
    population->setTitle(QString("generation %1").arg(report.last_generation));
    if (!report.objective_names.empty()) {
      front_plot->setAxisTitle(QwtPlot::xBottom,
                               QString::fromStdString(report.objective_names[kx]));
      front_plot->setAxisTitle(QwtPlot::yLeft, QString::fromStdString(report.objective_names[ky]));
    }
    front_plot->replot();
    hv_plot->replot();
  }
};

ParetoPlot::ParetoPlot(QWidget* parent) : QWidget(parent), impl_(std::make_unique<Impl>()) {
  Impl& d = *impl_;
  auto* layout = new QVBoxLayout(this);
  auto* axes = new QHBoxLayout;
  d.x_axis = new QComboBox(this);
  d.y_axis = new QComboBox(this);
  axes->addWidget(new QWidget(this), 1);
  axes->addWidget(d.x_axis);
  axes->addWidget(d.y_axis);
  layout->addLayout(axes);
  auto* plots = new QHBoxLayout;
  d.front_plot = new QwtPlot(this);
  d.front_plot->setTitle(tr("Evaluations and front"));
  d.front_plot->setCanvasBackground(Qt::white);
  d.front_plot->insertLegend(new QwtLegend(), QwtPlot::BottomLegend);
  (new QwtPlotGrid)->attach(d.front_plot);
  d.all = Impl::scatter(d.front_plot, tr("all evaluations"), QColor(150, 150, 150, 110), 5, true);
  d.population = Impl::scatter(d.front_plot, tr("population"), QColor(40, 100, 220), 9, true);
  d.front = Impl::scatter(d.front_plot, tr("front"), QColor(210, 30, 30), 13, false);
  d.hv_plot = new QwtPlot(this);
  d.hv_plot->setTitle(tr("Hypervolume"));
  d.hv_plot->setCanvasBackground(Qt::white);
  d.hv_plot->setAxisTitle(QwtPlot::xBottom, tr("evaluations"));
  (new QwtPlotGrid)->attach(d.hv_plot);
  d.hypervolume = new QwtPlotCurve(tr("archive hypervolume"));
  d.hypervolume->setPen(QPen(QColor(40, 100, 220), 2));
  d.hypervolume->setSymbol(new QwtSymbol(QwtSymbol::Ellipse, QBrush(QColor(40, 100, 220)),
                                         QPen(Qt::NoPen), QSize(6, 6)));
  d.hypervolume->attach(d.hv_plot);
  d.gene_plot = new QwtPlot(this);
  d.gene_plot->setTitle(tr("Genes per generation"));
  d.gene_plot->setCanvasBackground(Qt::white);
  d.gene_plot->setAxisTitle(QwtPlot::xBottom, tr("generation"));
  d.gene_plot->setAxisScale(QwtPlot::yLeft, 0.0, 1.0);
  (new QwtPlotGrid)->attach(d.gene_plot);
  d.gene_values = Impl::scatter(d.gene_plot, tr("population"), QColor(40, 100, 220, 150), 6, true);
  d.gene_medians = new QwtPlotCurve(tr("median"));
  d.gene_medians->setPen(QPen(QColor(210, 30, 30), 2));
  d.gene_medians->attach(d.gene_plot);
  d.gene = new QComboBox(this);
  axes->insertWidget(0, new QLabel(tr("Gene"), this));
  axes->insertWidget(1, d.gene);
  // The front on the left; hypervolume and gene distributions share the right side.
  auto* tabs = new QTabWidget(this);
  tabs->addTab(d.hv_plot, tr("Hypervolume"));
  tabs->addTab(d.gene_plot, tr("Genes"));
  plots->addWidget(d.front_plot, 3);
  plots->addWidget(tabs, 2);
  layout->addLayout(plots, 1);
  // Axis choice only matters with three objectives (shown once a run with three is loaded).
  d.x_axis->setVisible(false);
  d.y_axis->setVisible(false);
  d.front_plot->canvas()->installEventFilter(this);
  d.front_plot->canvas()->setMouseTracking(true);
  const auto axes_changed = [this] {
    setAxes(impl_->x_axis->currentIndex(), impl_->y_axis->currentIndex());
  };
  connect(d.x_axis, qOverload<int>(&QComboBox::activated), this, axes_changed);
  connect(d.gene, qOverload<int>(&QComboBox::activated), this, [this] { impl_->redraw(); });
  connect(d.y_axis, qOverload<int>(&QComboBox::activated), this, axes_changed);
}

ParetoPlot::~ParetoPlot() = default;

QWidget* ParetoPlot::canvas() const {
  return impl_->front_plot->canvas();
}
std::size_t ParetoPlot::pointCount() const {
  return impl_->report.evaluations.size();
}

void ParetoPlot::showData(const PlotData& report) {
  Impl& d = *impl_;
  const bool objectives_changed = report.objective_names != d.report.objective_names;
  if (report.gene_names != d.report.gene_names) {
    d.gene->clear();
    for (const auto& name : report.gene_names) {
      d.gene->addItem(QString::fromStdString(name));
    }
  }
  d.report = report;
  if (objectives_changed) {
    d.x_axis->clear();
    d.y_axis->clear();
    for (const auto& name : report.objective_names) {
      d.x_axis->addItem(QString::fromStdString(name));
      d.y_axis->addItem(QString::fromStdString(name));
    }
    d.kx = 0;
    d.ky = report.objective_names.size() > 1 ? 1 : 0;
    d.x_axis->setCurrentIndex(d.kx);
    d.y_axis->setCurrentIndex(d.ky);
    // Axis choice matters with three objectives.
    d.x_axis->setVisible(report.objective_names.size() > 2);
    d.y_axis->setVisible(report.objective_names.size() > 2);
  }
  d.redraw();
}

void ParetoPlot::setAxes(int x_objective, int y_objective) {
  impl_->kx = std::max(0, x_objective);
  impl_->ky = std::max(0, y_objective);
  impl_->redraw();
}

std::optional<QPoint> ParetoPlot::canvasPosition(std::int64_t id) const {
  const Impl& d = *impl_;
  for (const auto& e : d.report.evaluations) {
    if (e.id == id) {
      const double x = d.front_plot->transform(QwtPlot::xBottom, e.values[d.kx]);
      const double y = d.front_plot->transform(QwtPlot::yLeft, e.values[d.ky]);
      return QPoint(int(std::lround(x)), int(std::lround(y)));
    }
  }
  return std::nullopt;
}

std::optional<std::int64_t> ParetoPlot::individualAt(const QPoint& position) const {
  const Impl& d = *impl_;
  std::optional<std::int64_t> best;
  double best_distance = 8.0;  // pixels
  for (const auto& e : d.report.evaluations) {
    const double x = d.front_plot->transform(QwtPlot::xBottom, e.values[d.kx]);
    const double y = d.front_plot->transform(QwtPlot::yLeft, e.values[d.ky]);
    const double distance = std::hypot(x - position.x(), y - position.y());
    if (distance < best_distance) {
      best_distance = distance;
      best = e.id;
    }
  }
  return best;
}

bool ParetoPlot::eventFilter(QObject* watched, QEvent* event) {
  if (watched == impl_->front_plot->canvas()) {
    if (event->type() == QEvent::MouseButtonRelease) {
      if (const auto id = individualAt(static_cast<QMouseEvent*>(event)->pos())) {
        emit individualSelected(*id);
      }
    } else if (event->type() == QEvent::MouseMove) {
      const auto* mouse = static_cast<QMouseEvent*>(event);
      if (const auto id = individualAt(mouse->pos())) {
        for (const auto& e : impl_->report.evaluations) {
          if (e.id == *id) {
            QString text = tr("individual %1 (generation %2)").arg(e.id).arg(e.generation);
            for (std::size_t k = 0; k < impl_->report.objective_names.size(); ++k) {
              text += QString("\n%1: %2")
                          .arg(QString::fromStdString(impl_->report.objective_names[k]))
                          .arg(e.values[k], 0, 'f', 4);
            }
            QToolTip::showText(mouse->globalPos(), text, impl_->front_plot->canvas());
          }
        }
      }
    }
  }
  return QWidget::eventFilter(watched, event);
}

bool ParetoPlot::exportTo(const QString& path) const {
  QwtPlotRenderer renderer;
  const QString base = path.left(path.lastIndexOf('.'));
  const QString extension = path.mid(path.lastIndexOf('.') + 1);
  if (extension != "png" && extension != "svg") {
    return false;
  }
  renderer.renderDocument(impl_->front_plot, path, extension, QSizeF(160, 120), 110);
  renderer.renderDocument(impl_->hv_plot, base + "-hypervolume." + extension, extension,
                          QSizeF(160, 120), 110);
  renderer.renderDocument(impl_->gene_plot, base + "-genes." + extension, extension,
                          QSizeF(160, 120), 110);
  return true;
}

}  // namespace dyret
