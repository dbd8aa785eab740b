#pragma once

#include <QColor>
#include <QStringList>
#include <QWidget>
#include <memory>
#include <optional>

#include "widgets/plot_data.h"

namespace dyret {

/// The live Pareto plot of a run (Qwt, hidden behind a pimpl): every evaluation as a faint point,
/// the last population coloured by its generation, the front of all evaluations highlighted; a
/// choice of axes when there are three objectives; hovering shows an individual's values,
/// clicking selects it. Where the run knows how far apart the physics engines walked its
/// individuals, the points can be coloured by that disagreement instead, with a colour bar.
/// Also a hypervolume-over-evaluations curve.
class ParetoPlot : public QWidget {
  Q_OBJECT

 public:
  /// What the colour of a point tells.
  enum class PointColour { kGeneration, kEngineDisagreement };

  explicit ParetoPlot(QWidget* parent = nullptr);
  ~ParetoPlot() override;

  void showData(const PlotData& data);
  /// Objective indices on the axes.
  void setAxes(int x_objective, int y_objective);
  /// The individual nearest to a canvas position (pixels), if within a few pixels.
  std::optional<std::int64_t> individualAt(const QPoint& canvas_position) const;
  /// Canvas position of an individual's point (for tests and scripts).
  std::optional<QPoint> canvasPosition(std::int64_t id) const;
  QWidget* canvas() const;
  std::size_t pointCount() const;
  /// Highlights an individual (a click does too); nullopt clears it.
  void setSelected(std::optional<std::int64_t> id);
  std::optional<std::int64_t> selected() const;
  /// Front points flagged as beyond the robot's servos.
  std::size_t unfollowableCount() const;
  /// What the user reads (for tests): axis titles, the gene plot's, the population's legend.
  QString axisTitle(bool x) const;
  QString geneAxisTitle() const;
  QString populationTitle() const;
  /// Colours by disagreement only once the run holds some (the choice is offered then).
  void setPointColour(PointColour colour);
  PointColour pointColour() const;
  bool canColourByDisagreement() const;
  /// Points coloured by their disagreement, and the colour of one (nullopt: not coloured by it).
  std::size_t shadedCount() const;
  std::optional<QColor> shadeOf(std::int64_t id) const;
  /// The "No run shown" hint over empty axes.
  bool showsEmptyHint() const;
  /// Saves the plots as PNG or SVG (by the extension): the front at `path`, the hypervolume and
  /// the genes beside it (NAME-hypervolume.EXT, NAME-genes.EXT). @return the files written, none
  /// for another extension.
  QStringList exportTo(const QString& path) const;

 signals:
  void individualSelected(qint64 id);

 protected:
  bool eventFilter(QObject* watched, QEvent* event) override;

 private:
  struct Impl;
  std::unique_ptr<Impl> impl_;
};

}  // namespace dyret
