#pragma once

// Includes Qwt: only for the files built as C++17 (see plot_data.h).
#include <qwt_color_map.h>
#include <qwt_interval.h>
#include <qwt_plot_item.h>

#include <QPointF>
#include <QVector>

namespace dyret {

/// Scatter points each filled with the colour its own value has on a colour scale (a Qwt curve
/// draws every point with one symbol).
class ShadedPoints : public QwtPlotItem {
 public:
  struct Point {
    QPointF position;
    double value{0.0};
  };

  /// `range` is the scale's span: values beyond it take the colour of its nearer end.
  ShadedPoints(const QString& title, const QwtInterval& range, int size);

  void setPoints(QVector<Point> points);
  const QVector<Point>& points() const { return points_; }
  QColor colourOf(double value) const;
  /// A copy of the colour scale, for a colour bar beside the plot (which takes ownership).
  QwtColorMap* newColourMap() const;
  const QwtInterval& range() const { return range_; }

  int rtti() const override { return QwtPlotItem::Rtti_PlotUserItem; }
  QRectF boundingRect() const override;
  void draw(QPainter* painter, const QwtScaleMap& x_map, const QwtScaleMap& y_map,
            const QRectF& canvas) const override;

 private:
  QwtInterval range_;
  int size_;
  QwtLinearColorMap colours_;
  QVector<Point> points_;
};

}  // namespace dyret
