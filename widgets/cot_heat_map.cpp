#include "widgets/cot_heat_map.h"

#include <QMouseEvent>
#include <QPainter>
#include <QPainterPath>
#include <algorithm>
#include <cmath>

namespace dyret {

namespace {

/// Viridis at five stops, interpolated: dark blue-violet (low) to yellow (high).
QColor viridis(double t) {
  static const std::array<QColor, 5> stops = {QColor(68, 1, 84), QColor(59, 82, 139),
                                              QColor(33, 145, 140), QColor(94, 201, 98),
                                              QColor(253, 231, 37)};
  t = std::clamp(t, 0.0, 1.0) * (stops.size() - 1);
  const std::size_t i = std::min<std::size_t>(static_cast<std::size_t>(t), stops.size() - 2);
  const double f = t - static_cast<double>(i);
  const auto mix = [f](int a, int b) { return static_cast<int>(std::lround(a + f * (b - a))); };
  return QColor(mix(stops[i].red(), stops[i + 1].red()),
                mix(stops[i].green(), stops[i + 1].green()),
                mix(stops[i].blue(), stops[i + 1].blue()));
}

}  // namespace

CotHeatMap::CotHeatMap(QWidget* parent) : QWidget(parent) {
  setMouseTracking(false);
  for (CotPrediction& p : data_.predictions) {
    p.cot = INFINITY;
  }
}

void CotHeatMap::setData(const CotHeatMapData& data) {
  data_ = data;
  update();
}

QRectF CotHeatMap::gridRect() const {
  // Room for the axis labels on the left and at the bottom, the caption on top.
  const QRectF area = QRectF(rect()).adjusted(58, 40, -10, -40);
  const double side = std::min(area.width(), area.height());
  return {area.left(), area.top(), side, side};
}

QRectF CotHeatMap::cellRect(GridCell cell) const {
  const QRectF grid = gridRect();
  const double w = grid.width() / 5.0;
  // Tibia grows upwards.
  return {grid.left() + cell.femur * w, grid.top() + (4 - cell.tibia) * w, w, w};
}

std::optional<GridCell> CotHeatMap::cellAt(const QPoint& point) const {
  for (int i = 0; i < 25; ++i) {
    if (cellRect(GridCell::ofIndex(i)).contains(point)) {
      return GridCell::ofIndex(i);
    }
  }
  return std::nullopt;
}

void CotHeatMap::mousePressEvent(QMouseEvent* event) {
  if (const auto cell = cellAt(event->pos())) {
    emit cellClicked(cell->index());
  }
}

void CotHeatMap::paintEvent(QPaintEvent*) {
  QPainter p(this);
  p.setRenderHint(QPainter::Antialiasing);
  p.fillRect(rect(), palette().window());
  double lo = INFINITY, hi = -INFINITY;
  for (const CotPrediction& c : data_.predictions) {
    if (c.known() && std::isfinite(c.cot)) {
      lo = std::min(lo, c.cot);
      hi = std::max(hi, c.cot);
    }
  }
  QFont small = font();
  small.setPointSizeF(font().pointSizeF() * 0.85);
  for (int i = 0; i < 25; ++i) {
    const GridCell cell = GridCell::ofIndex(i);
    const CotPrediction& c = data_.predictions[static_cast<std::size_t>(i)];
    const QRectF r = cellRect(cell).adjusted(1, 1, -1, -1);
    if (!c.known() || !std::isfinite(c.cot)) {
      p.fillRect(r, QColor(90, 90, 90));
      p.setPen(QColor(200, 200, 200));
      p.drawText(r, Qt::AlignCenter, tr("no walks"));
      continue;
    }
    const double t = hi > lo ? (c.cot - lo) / (hi - lo) : 0.5;
    const QColor fill = viridis(t);
    p.fillRect(r, fill);
    if (!std::isfinite(c.sd_mean)) {
      p.fillRect(r, QBrush(QColor(255, 255, 255, 90), Qt::BDiagPattern));
    }
    p.setPen(t > 0.6 ? Qt::black : Qt::white);
    const QString sd =
        std::isfinite(c.sd_mean) ? QString::number(c.sd_mean, 'f', 2) : QStringLiteral("∞");
    p.setFont(font());
    p.drawText(r.adjusted(0, 0, 0, -r.height() * 0.3), Qt::AlignCenter,
               QString::number(c.cot, 'f', 2));
    p.setFont(small);
    p.drawText(r.adjusted(0, r.height() * 0.35, 0, 0), Qt::AlignCenter, "± " + sd);
    if (c.extrapolated) {
      p.setPen(QPen(QColor(255, 255, 255, 160), 1, Qt::DotLine));
      p.drawRect(r.adjusted(3, 3, -3, -3));
    }
  }
  p.setFont(font());
  // The path: a line through the centres of the cells walked, a dot on each.
  if (data_.path.size() > 1) {
    QPainterPath line;
    line.moveTo(cellRect(data_.path.front()).center());
    for (std::size_t k = 1; k < data_.path.size(); ++k) {
      line.lineTo(cellRect(data_.path[k]).center());
    }
    p.setPen(QPen(QColor(255, 120, 40), 3, Qt::SolidLine, Qt::RoundCap, Qt::RoundJoin));
    p.setBrush(Qt::NoBrush);
    p.drawPath(line);
  }
  p.setBrush(QColor(255, 120, 40));
  p.setPen(Qt::NoPen);
  for (const GridCell& c : data_.path) {
    p.drawEllipse(cellRect(c).center(), 4, 4);
  }
  if (data_.next && data_.current && *data_.next != *data_.current) {
    p.setBrush(Qt::NoBrush);
    p.setPen(QPen(Qt::white, 2, Qt::DashLine));
    p.drawRect(cellRect(*data_.next).adjusted(4, 4, -4, -4));
  }
  if (data_.current) {
    p.setBrush(Qt::NoBrush);
    p.setPen(QPen(Qt::white, 4));
    p.drawRect(cellRect(*data_.current).adjusted(2, 2, -2, -2));
  }
  // Axes: femur extension across, tibia extension up (mm).
  p.setPen(palette().windowText().color());
  const QRectF grid = gridRect();
  for (int k = 0; k < 5; ++k) {
    const QRectF column = cellRect(GridCell{k, 0});
    p.drawText(QRectF(column.left(), grid.bottom() + 2, column.width(), 16), Qt::AlignCenter,
               QString::number(12.5 * k, 'g', 3));
    const QRectF row = cellRect(GridCell{0, k});
    p.drawText(QRectF(grid.left() - 56, row.top(), 52, row.height()),
               Qt::AlignRight | Qt::AlignVCenter, QString::number(20 * k));
  }
  p.drawText(QRectF(grid.left(), grid.bottom() + 18, grid.width(), 18), Qt::AlignCenter,
             tr("femur extension (mm)"));
  p.save();
  p.translate(grid.left() - 44, grid.center().y());
  p.rotate(-90);
  p.drawText(QRectF(-grid.height() / 2, -16, grid.height(), 16), Qt::AlignCenter,
             tr("tibia extension (mm)"));
  p.restore();
  p.drawText(QRectF(4, 2, width() - 8, 36), Qt::AlignLeft | Qt::AlignVCenter | Qt::TextWordWrap,
             data_.caption);
}

}  // namespace dyret
