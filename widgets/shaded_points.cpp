#include "widgets/shaded_points.h"

#include <qwt_scale_map.h>

#include <QPainter>
#include <algorithm>

namespace dyret {

namespace {

/// Green where the engines agree, yellow at a fifth of the scale, red at its end.
void setColourStops(QwtLinearColorMap& map) {
  map.setColorInterval(QColor(39, 174, 96), QColor(192, 57, 43));
  map.addColorStop(0.2, QColor(241, 196, 15));
}

}  // namespace

ShadedPoints::ShadedPoints(const QString& title, const QwtInterval& range, int size)
    : QwtPlotItem(QwtText(title)), range_(range), size_(size) {
  setColourStops(colours_);
  setRenderHint(QwtPlotItem::RenderAntialiased);
  setZ(19);  // under the curves (20): the front's rings and the selected star show over it
}

void ShadedPoints::setPoints(QVector<Point> points) {
  points_ = std::move(points);
  itemChanged();
}

QColor ShadedPoints::colourOf(double value) const {
  const double clamped = std::clamp(value, range_.minValue(), range_.maxValue());
  return colours_.color(range_, clamped);
}

QwtColorMap* ShadedPoints::newColourMap() const {
  auto* map = new QwtLinearColorMap;
  setColourStops(*map);
  return map;
}

QRectF ShadedPoints::boundingRect() const {
  if (points_.isEmpty())
    return QRectF(1.0, 1.0, -2.0, -2.0);  // Qwt's "no extent"
  double left = points_.front().position.x(), right = left;
  double top = points_.front().position.y(), bottom = top;
  for (const Point& p : points_) {
    left = std::min(left, p.position.x());
    right = std::max(right, p.position.x());
    top = std::min(top, p.position.y());
    bottom = std::max(bottom, p.position.y());
  }
  return QRectF(left, top, right - left, bottom - top);
}

void ShadedPoints::draw(QPainter* painter, const QwtScaleMap& x_map, const QwtScaleMap& y_map,
                        const QRectF&) const {
  painter->save();
  const double radius = size_ / 2.0;
  for (const Point& p : points_) {
    const QColor colour = colourOf(p.value);
    painter->setPen(QPen(colour.darker(140), 1));
    painter->setBrush(colour);
    const QPointF centre(x_map.transform(p.position.x()), y_map.transform(p.position.y()));
    painter->drawEllipse(centre, radius, radius);
  }
  painter->restore();
}

}  // namespace dyret
