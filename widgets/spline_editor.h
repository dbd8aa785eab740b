#pragma once

#include <QWidget>
#include <optional>
#include <vector>

#include "engine/gait/gait_params.h"

namespace dyret {

/// One leg's foot path, drawn in a side view (y forward, z up) and a top view (y forward, x
/// inwards), in the gait frame (mm, the ground at z = 0). The control points can be dragged; the
/// ground line, the stance (solid) and swing (dashed) parts of the loop and, for the
/// variable-complexity controller, the complexity windows of its points are drawn.
class SplineEditor : public QWidget {
  Q_OBJECT

 public:
  explicit SplineEditor(QWidget* parent = nullptr);

  void setGait(const GaitParams& gait);
  const GaitParams& gait() const { return gait_; }
  void setComplexity(double complexity);
  /// The robot's controller lifts each foot for this share whatever the gait says: the stance
  /// and swing shares shown are the robot's. Unset: the gait's own.
  void setFixedLiftDuration(std::optional<double> lift);
  /// Control points to draw in red (indices as controlPoints()).
  void markProblemPoints(const std::vector<int>& points);

  /// The editable points in the gait frame (mm): high-level P0..P4; variable complexity: ground
  /// front, ground back, air 1, air 2, air 3.
  std::vector<QPointF> sidePoints() const;  ///< (y, z)
  /// Widget position of a control point in the side view (for tests and scripts).
  QPointF sideViewPosition(int point) const;
  /// What a drag ran into ("Step length at its limit: 300 mm"), empty when nothing.
  const QString& limitNote() const { return limit_note_; }
  /// The side view's forward extent (mm): it grows for long steps.
  double viewHalfWidthMm() const { return half_y_; }
  /// Moves a control point to a side-view position (y, z in mm) as a drag would.
  void moveSidePoint(int point, const QPointF& y_z_mm);

 signals:
  /// While dragging.
  void gaitEdited(const dyret::GaitParams& gait);
  /// When a drag ends: the gait before it and after it (for undo).
  void editFinished(const dyret::GaitParams& before, const dyret::GaitParams& after);

 protected:
  void paintEvent(QPaintEvent* event) override;
  void mousePressEvent(QMouseEvent* event) override;
  void mouseMoveEvent(QMouseEvent* event) override;
  void mouseReleaseEvent(QMouseEvent* event) override;
  QSize sizeHint() const override { return {520, 520}; }

 private:
  QRectF sideRect() const;
  QRectF topRect() const;
  QPointF toSide(double y, double z) const;
  QPointF toTop(double y, double x) const;
  QPointF fromSide(const QPointF& p) const;
  QPointF fromTop(const QPointF& p) const;
  std::vector<double> pointX() const;
  void moveTopPoint(int point, double x_mm);
  /// A gait field's value within its range; a clamp is noted (limitNote) for the drag.
  double clampField(const char* key, int component, double value);
  /// The views' extents for the points shown (not changed while a point is dragged).
  void fitView();

  GaitParams gait_{HighLevelGait{}};
  double complexity_{0.5};
  std::optional<double> fixed_lift_duration_;
  std::vector<int> problems_;
  std::optional<int> dragging_;
  bool dragging_top_{false};
  GaitParams before_drag_{HighLevelGait{}};
  QString limit_note_;
  double half_y_{200.0};  ///< the views span y -half_y_..half_y_ (mm)
  double z_max_{130.0};   ///< and z up to z_max_ (mm)
};

}  // namespace dyret
