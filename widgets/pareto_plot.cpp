#include "widgets/pareto_plot.h"

#include <qwt_legend.h>
#include <qwt_plot.h>
#include <qwt_plot_canvas.h>
#include <qwt_plot_curve.h>
#include <qwt_plot_grid.h>
#include <qwt_plot_renderer.h>
#include <qwt_scale_widget.h>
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
#include <functional>
#include <map>

#include "widgets/shaded_points.h"

namespace dyret {

struct ParetoPlot::Impl {
  QwtPlot* front_plot{nullptr};
  QwtPlot* hv_plot{nullptr};
  QwtPlotCurve* all{nullptr};
  QwtPlotCurve* population{nullptr};
  QwtPlotCurve* front{nullptr};
  QwtPlotCurve* unfollowable{nullptr};
  QwtPlotCurve* selected{nullptr};
  std::optional<std::int64_t> selected_id;
  QLabel* empty_hint{nullptr};
  QwtPlotCurve* hypervolume{nullptr};
  QwtPlot* gene_plot{nullptr};
  QwtPlotCurve* gene_values{nullptr};
  QwtPlotCurve* gene_medians{nullptr};
  QComboBox* gene{nullptr};
  QComboBox* x_axis{nullptr};
  QComboBox* y_axis{nullptr};
  QWidget* axes_label{nullptr};
  ShadedPoints* shaded{nullptr};
  QComboBox* colour_by{nullptr};
  QWidget* colour_label{nullptr};
  PointColour point_colour{PointColour::kGeneration};
  std::map<std::int64_t, double> disagreement;  ///< of report.disagreement, by individual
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

  const PlotFlag* flagOf(std::int64_t id) const {
    for (const PlotFlag& f : report.unfollowable) {
      if (f.id == id)
        return &f;
    }
    return nullptr;
  }

  std::optional<double> disagreementOf(std::int64_t id) const {
    const auto found = disagreement.find(id);
    return found == disagreement.end() ? std::nullopt : std::optional<double>(found->second);
  }

  bool coloursByDisagreement() const {
    return point_colour == PointColour::kEngineDisagreement && !disagreement.empty();
  }

  /// Disagreement colours replace the population's generation colour, with a bar to read them.
  void redrawShades(const std::function<double(const PlotPoint&, int)>& value) {
    const bool shown = coloursByDisagreement();
    QVector<ShadedPoints::Point> points;
    if (shown) {
      for (const auto& e : report.evaluations) {
        if (const auto d = disagreementOf(e.id))
          points.push_back({QPointF(value(e, kx), value(e, ky)), 100.0 * *d});
      }
    }
    shaded->setPoints(points);
    shaded->setVisible(shown);
    population->setVisible(!shown);
    population->setItemAttribute(QwtPlotItem::Legend, !shown);
    front_plot->updateLegend(population);  // Qwt only tells the legend of items still on it
    front_plot->enableAxis(QwtPlot::yRight, shown);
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
    QVector<QPointF> flagged_points, selected_points;
    for (const auto& e : report.evaluations) {
      if (flagOf(e.id) != nullptr)
        flagged_points.push_back({value(e, kx), value(e, ky)});
      if (selected_id && e.id == *selected_id)
        selected_points.push_back({value(e, kx), value(e, ky)});
    }
    unfollowable->setSamples(flagged_points);
    selected->setSamples(selected_points);
    redrawShades(value);
    empty_hint->setVisible(report.evaluations.empty());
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
          gene_points.push_back({double(generation + 1) + jitter, members[m][g]});
          values.push_back(members[m][g]);
        }
      }
      if (!values.empty()) {
        std::sort(values.begin(), values.end());
        median_points.push_back({double(generation + 1), values[values.size() / 2]});
      }
    }
    gene_values->setSamples(gene_points);
    gene_medians->setSamples(median_points);
    const bool in_units =
        g >= 0 && g < int(report.genes_in_units.size()) && report.genes_in_units[std::size_t(g)];
    if (in_units) {
      gene_plot->setAxisAutoScale(QwtPlot::yLeft);
    } else {
      gene_plot->setAxisScale(QwtPlot::yLeft, 0.0, 1.0);
    }
    gene_plot->setAxisTitle(QwtPlot::yLeft,
                            g >= 0 && g < int(report.gene_titles.size())
                                ? QString::fromStdString(report.gene_titles[std::size_t(g)])
                                : QString());
    gene_plot->replot();
    all->setSamples(all_points);
    population->setSamples(population_points);
    front->setSamples(front_points);
    hypervolume->setSamples(hv_points);
    // The population's colour tells its generation: blue early, green late (the front is red,
    // points the robot cannot follow orange, the selected individual black).
    const double t = report.generations_planned > 1
                         ? double(report.generations_done) / report.generations_planned
                         : 1.0;
    const QColor colour =
        QColor::fromHsvF(0.62 - 0.29 * std::clamp(t, 0.0, 1.0), 0.8, 0.8);
    population->setSymbol(
        new QwtSymbol(QwtSymbol::Ellipse, QBrush(colour), QPen(colour.darker(130)), QSize(9, 9)));
    // Generations are counted from 1 everywhere the user reads them.
    population->setTitle(QString("population, generation %1").arg(report.last_generation + 1));
    if (!report.objective_names.empty()) {
      const auto title = [this](int k) {
        return QString::fromStdString(k < int(report.objective_titles.size())
                                          ? report.objective_titles[std::size_t(k)]
                                          : report.objective_names[std::size_t(k)]);
      };
      front_plot->setAxisTitle(QwtPlot::xBottom, title(kx));
      front_plot->setAxisTitle(QwtPlot::yLeft, title(ky));
    }
    front_plot->replot();
    hv_plot->replot();
  }
};

ParetoPlot::ParetoPlot(QWidget* parent) : QWidget(parent), impl_(std::make_unique<Impl>()) {
  Impl& d = *impl_;
  auto* layout = new QHBoxLayout(this);
  layout->setContentsMargins(0, 0, 0, 0);
  // The front with its axis choice on the left (shown with three objectives), the hypervolume
  // and the genes (with the gene choice) in tabs on the right: no row is spent above the plots.
  auto* left = new QVBoxLayout;
  auto* axes = new QHBoxLayout;
  d.x_axis = new QComboBox(this);
  d.y_axis = new QComboBox(this);
  axes->addWidget(new QLabel(tr("x, y:"), this));
  axes->addWidget(d.x_axis);
  axes->addWidget(d.y_axis);
  axes->addStretch(1);
  d.colour_label = new QLabel(tr("Colour:"), this);
  d.colour_by = new QComboBox(this);
  d.colour_by->setObjectName("colour_by");
  d.colour_by->addItem(tr("generation"));
  d.colour_by->addItem(tr("engine disagreement"));
  d.colour_by->setToolTip(tr("Colour the points by how far apart the two physics engines walked "
                             "them (from a transfer check, or the engine_disagreement objective)"));
  axes->addWidget(d.colour_label);
  axes->addWidget(d.colour_by);
  left->addLayout(axes);
  d.front_plot = new QwtPlot(this);
  QwtText front_title(tr("Evaluations and front"));
  QFont title_font = front_title.font();
  title_font.setPointSizeF(title_font.pointSizeF() * 1.1);
  title_font.setBold(true);
  front_title.setFont(title_font);
  d.front_plot->setTitle(front_title);
  d.front_plot->setCanvasBackground(Qt::white);
  d.front_plot->insertLegend(new QwtLegend(), QwtPlot::BottomLegend);
  (new QwtPlotGrid)->attach(d.front_plot);
  d.all = Impl::scatter(d.front_plot, tr("all evaluations"), QColor(150, 150, 150, 110), 5, true);
  d.all->setZ(18);  // under everything else, the disagreement colours included
  d.population = Impl::scatter(d.front_plot, tr("population"), QColor(40, 100, 220), 9, true);
  d.front = Impl::scatter(d.front_plot, tr("front"), QColor(210, 30, 30), 13, false);
  d.unfollowable = new QwtPlotCurve(tr("beyond the servos"));
  d.unfollowable->setStyle(QwtPlotCurve::NoCurve);
  d.unfollowable->setSymbol(new QwtSymbol(QwtSymbol::XCross, QBrush(Qt::NoBrush),
                                          QPen(QColor(230, 126, 34), 2), QSize(13, 13)));
  d.unfollowable->attach(d.front_plot);
  d.selected = new QwtPlotCurve(tr("selected"));
  d.selected->setStyle(QwtPlotCurve::NoCurve);
  d.selected->setSymbol(new QwtSymbol(QwtSymbol::Star2, QBrush(Qt::black), QPen(Qt::black, 1),
                                      QSize(17, 17)));
  d.selected->attach(d.front_plot);
  // Disagreement in percent: green where the engines agree, yellow at transfer's default 10 %
  // tolerance, red from 50 % (a gait that walks in one engine and falls in the other is 100 %).
  d.shaded = new ShadedPoints(tr("engine disagreement"), QwtInterval(0.0, 50.0), 9);
  d.shaded->attach(d.front_plot);
  d.shaded->setVisible(false);
  QwtScaleWidget* colour_bar = d.front_plot->axisWidget(QwtPlot::yRight);
  colour_bar->setColorBarEnabled(true);
  colour_bar->setColorBarWidth(12);
  colour_bar->setColorMap(d.shaded->range(), d.shaded->newColourMap());
  d.front_plot->setAxisScale(QwtPlot::yRight, 0.0, 50.0);
  d.front_plot->setAxisTitle(QwtPlot::yRight, tr("engine disagreement (%)"));
  d.front_plot->enableAxis(QwtPlot::yRight, false);
  d.empty_hint = new QLabel(tr("No run shown: Evolution › New run…, or File › Open run…"),
                            d.front_plot->canvas());
  d.empty_hint->setObjectName("empty_hint");
  d.empty_hint->setStyleSheet("color: #7f8c8d; font-size: 14pt; background: transparent;");
  d.empty_hint->move(20, 20);
  d.empty_hint->adjustSize();
  d.hv_plot = new QwtPlot(this);

  d.hv_plot->setCanvasBackground(Qt::white);
  d.hv_plot->setAxisTitle(QwtPlot::xBottom, tr("evaluations"));
  d.hv_plot->setAxisTitle(QwtPlot::yLeft, tr("hypervolume"));
  (new QwtPlotGrid)->attach(d.hv_plot);
  d.hypervolume = new QwtPlotCurve(tr("archive hypervolume"));
  d.hypervolume->setPen(QPen(QColor(40, 100, 220), 2));
  d.hypervolume->setSymbol(new QwtSymbol(QwtSymbol::Ellipse, QBrush(QColor(40, 100, 220)),
                                         QPen(Qt::NoPen), QSize(6, 6)));
  d.hypervolume->attach(d.hv_plot);
  d.gene_plot = new QwtPlot(this);

  d.gene_plot->setCanvasBackground(Qt::white);
  d.gene_plot->setAxisTitle(QwtPlot::xBottom, tr("generation"));
  d.gene_plot->setAxisScale(QwtPlot::yLeft, 0.0, 1.0);
  (new QwtPlotGrid)->attach(d.gene_plot);
  d.gene_values = Impl::scatter(d.gene_plot, tr("population"), QColor(40, 100, 220, 150), 6, true);
  d.gene_medians = new QwtPlotCurve(tr("median"));
  d.gene_medians->setPen(QPen(QColor(210, 30, 30), 2));
  d.gene_medians->attach(d.gene_plot);
  auto* genes_tab = new QWidget(this);
  auto* genes_layout = new QVBoxLayout(genes_tab);
  genes_layout->setContentsMargins(0, 0, 0, 0);
  auto* gene_row = new QHBoxLayout;
  d.gene = new QComboBox(genes_tab);
  d.gene->setSizeAdjustPolicy(QComboBox::AdjustToContents);
  gene_row->addWidget(new QLabel(tr("Gene"), genes_tab));
  gene_row->addWidget(d.gene);
  gene_row->addStretch(1);
  genes_layout->addLayout(gene_row);
  genes_layout->addWidget(d.gene_plot, 1);
  auto* tabs = new QTabWidget(this);
  tabs->addTab(d.hv_plot, tr("Hypervolume"));
  tabs->addTab(genes_tab, tr("Genes"));
  left->addWidget(d.front_plot, 1);
  // Qwt's own minimum (its legend, titles and a large canvas) would push the other docks away.
  for (QwtPlot* p : {d.front_plot, d.hv_plot, d.gene_plot})
    p->setMinimumSize(160, 160);
  layout->addLayout(left, 3);
  layout->addWidget(tabs, 2);
  // Axis choice only matters with three objectives (shown once a run with three is loaded).
  d.x_axis->setVisible(false);
  d.y_axis->setVisible(false);
  axes->itemAt(0)->widget()->setVisible(false);
  d.axes_label = axes->itemAt(0)->widget();
  d.front_plot->canvas()->installEventFilter(this);
  d.front_plot->canvas()->setMouseTracking(true);
  const auto axes_changed = [this] {
    setAxes(impl_->x_axis->currentIndex(), impl_->y_axis->currentIndex());
  };
  connect(d.x_axis, qOverload<int>(&QComboBox::activated), this, axes_changed);
  connect(d.gene, qOverload<int>(&QComboBox::activated), this, [this] { impl_->redraw(); });
  connect(d.y_axis, qOverload<int>(&QComboBox::activated), this, axes_changed);
  connect(d.colour_by, qOverload<int>(&QComboBox::activated), this, [this](int index) {
    setPointColour(index == 1 ? PointColour::kEngineDisagreement : PointColour::kGeneration);
  });
  d.colour_label->setVisible(false);
  d.colour_by->setVisible(false);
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
  d.disagreement.clear();
  for (const PlotDisagreement& known : report.disagreement)
    d.disagreement[known.id] = known.disagreement;
  d.colour_label->setVisible(!d.disagreement.empty());
  d.colour_by->setVisible(!d.disagreement.empty());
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
    d.axes_label->setVisible(report.objective_names.size() > 2);
  }
  d.redraw();
}

void ParetoPlot::setSelected(std::optional<std::int64_t> id) {
  impl_->selected_id = id;
  impl_->redraw();
}

std::optional<std::int64_t> ParetoPlot::selected() const {
  return impl_->selected_id;
}

std::size_t ParetoPlot::unfollowableCount() const {
  return impl_->report.unfollowable.size();
}

QString ParetoPlot::axisTitle(bool x) const {
  return impl_->front_plot->axisTitle(x ? QwtPlot::xBottom : QwtPlot::yLeft).text();
}

QString ParetoPlot::geneAxisTitle() const {
  return impl_->gene_plot->axisTitle(QwtPlot::yLeft).text();
}

QString ParetoPlot::populationTitle() const {
  return impl_->population->title().text();
}

void ParetoPlot::setPointColour(PointColour colour) {
  impl_->point_colour = colour;
  impl_->colour_by->setCurrentIndex(colour == PointColour::kEngineDisagreement ? 1 : 0);
  impl_->redraw();
}

ParetoPlot::PointColour ParetoPlot::pointColour() const {
  return impl_->point_colour;
}

bool ParetoPlot::canColourByDisagreement() const {
  return !impl_->disagreement.empty();
}

std::size_t ParetoPlot::shadedCount() const {
  return impl_->shaded->isVisible() ? std::size_t(impl_->shaded->points().size()) : 0;
}

std::optional<QColor> ParetoPlot::shadeOf(std::int64_t id) const {
  const auto d = impl_->disagreementOf(id);
  if (!impl_->coloursByDisagreement() || !d)
    return std::nullopt;
  return impl_->shaded->colourOf(100.0 * *d);
}

bool ParetoPlot::showsEmptyHint() const {
  return !impl_->empty_hint->isHidden();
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
        setSelected(*id);
        emit individualSelected(*id);
      }
    } else if (event->type() == QEvent::MouseMove) {
      const auto* mouse = static_cast<QMouseEvent*>(event);
      if (const auto id = individualAt(mouse->pos())) {
        for (const auto& e : impl_->report.evaluations) {
          if (e.id == *id) {
            QString text =
                tr("individual %1 (generation %2)").arg(e.id).arg(e.generation + 1);
            for (std::size_t k = 0; k < impl_->report.objective_names.size(); ++k) {
              text += QString("\n%1: %2")
                          .arg(QString::fromStdString(impl_->report.objective_names[k]))
                          .arg(e.values[k], 0, 'f', 4);
            }
            if (const auto d = impl_->disagreementOf(e.id)) {
              text += tr("\nengine disagreement: %1 %").arg(100.0 * *d, 0, 'f', 1);
            }
            if (const PlotFlag* flag = impl_->flagOf(e.id)) {
              text += tr("\nThe robot cannot follow it: %1")
                          .arg(QString::fromStdString(flag->reason));
            }
            QToolTip::showText(mouse->globalPos(), text, impl_->front_plot->canvas());
          }
        }
      }
    }
  }
  return QWidget::eventFilter(watched, event);
}

QStringList ParetoPlot::exportTo(const QString& path) const {
  QwtPlotRenderer renderer;
  const QString base = path.left(path.lastIndexOf('.'));
  const QString extension = path.mid(path.lastIndexOf('.') + 1);
  if (extension != "png" && extension != "svg") {
    return {};
  }
  const QStringList files = {path, base + "-hypervolume." + extension,
                             base + "-genes." + extension};
  renderer.renderDocument(impl_->front_plot, files[0], extension, QSizeF(160, 120), 110);
  renderer.renderDocument(impl_->hv_plot, files[1], extension, QSizeF(160, 120), 110);
  renderer.renderDocument(impl_->gene_plot, files[2], extension, QSizeF(160, 120), 110);
  return files;
}

}  // namespace dyret
