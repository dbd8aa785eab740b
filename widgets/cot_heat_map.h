#pragma once

#include <QWidget>
#include <array>
#include <optional>
#include <vector>

#include "engine/terrain/cot_map_model.h"

namespace dyret {

/// What the heat map shows: the map's 25 predictions for some terrain, where the legs are,
/// where they go next and where they have been.
struct CotHeatMapData {
  std::array<CotPrediction, 25> predictions{};
  std::optional<GridCell> current;
  std::optional<GridCell> next;
  std::vector<GridCell> path;  ///< the cells walked, in order
  QString caption;             ///< e.g. the features the map was asked for
};

/// The cost-of-transport map over the 5 × 5 leg-length grid (femur across, tibia up): each
/// cell coloured by its predicted COT (dark: low, bright: high) with the COT and the standard
/// deviation of its mean written in it, hatched while the uncertainty is unbounded; the current
/// cell ringed, the next one dashed, the adaptation's path drawn through the cells.
class CotHeatMap : public QWidget {
  Q_OBJECT

 public:
  explicit CotHeatMap(QWidget* parent = nullptr);
  void setData(const CotHeatMapData& data);
  const CotHeatMapData& data() const { return data_; }
  QSize sizeHint() const override { return {380, 340}; }
  QSize minimumSizeHint() const override { return {240, 220}; }
  /// The cell under a point of the widget, if any.
  std::optional<GridCell> cellAt(const QPoint& point) const;
  /// The rectangle a cell is drawn in.
  QRectF cellRect(GridCell cell) const;

 signals:
  void cellClicked(int index);

 protected:
  void paintEvent(QPaintEvent* event) override;
  void mousePressEvent(QMouseEvent* event) override;

 private:
  QRectF gridRect() const;
  CotHeatMapData data_;
};

}  // namespace dyret
