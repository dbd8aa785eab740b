#include "widgets/spline_editor.h"

#include <QMouseEvent>
#include <QPainter>
#include <QPainterPath>
#include <algorithm>
#include <cmath>

#include "engine/gait/complexity_map.h"
#include "engine/gait/foot_path.h"
#include "engine/gait/gait_fields.h"

namespace dyret {

namespace {

// Views span at least y -200..200 mm, z -30..130 mm (side) and x -60..60 mm (top), and grow
// to hold every control point with a margin (a long step, a high air point).
constexpr double kZMin = -30, kXMin = -60, kXMax = 60;
constexpr double kMinHalfY = 200, kMinZMax = 130;

}  // namespace

SplineEditor::SplineEditor(QWidget* parent) : QWidget(parent) {
  setMinimumSize(360, 360);
  setMouseTracking(false);
}

double SplineEditor::clampField(const char* key, int component, double value) {
  for (const GaitField& f : gaitFields(gait_)) {
    if (f.key == key && f.component == component) {
      const double clamped = std::clamp(value, f.min, f.max);
      if (clamped != value) {
        // Said where the user looks while dragging, not silently.
        limit_note_ = tr("%1 at its limit: %2 mm")
                          .arg(QString::fromUtf8(f.label.data(), int(f.label.size())))
                          .arg(clamped, 0, 'f', 0);
      }
      return clamped;
    }
  }
  return value;
}

void SplineEditor::fitView() {
  double half_y = kMinHalfY;
  double z_max = kMinZMax;
  for (const QPointF& point : sidePoints()) {
    half_y = std::max(half_y, std::abs(point.x()) + 50.0);
    z_max = std::max(z_max, point.y() + 30.0);
  }
  half_y_ = std::ceil(half_y / 100.0) * 100.0;
  z_max_ = std::ceil(z_max / 40.0) * 40.0 + 10.0;
}

void SplineEditor::setGait(const GaitParams& gait) {
  gait_ = gait;
  if (!dragging_) {
    fitView();  // not under the mouse: the scale stays while a point is dragged
  }
  update();
}

void SplineEditor::setComplexity(double complexity) {
  complexity_ = complexity;
  update();
}

void SplineEditor::setFixedLiftDuration(std::optional<double> lift) {
  fixed_lift_duration_ = lift;
  update();
}

void SplineEditor::markProblemPoints(const std::vector<int>& points) {
  problems_ = points;
  update();
}

QRectF SplineEditor::sideRect() const {
  return QRectF(50, 24, width() - 70, (height() - 90) * 0.6);
}
QRectF SplineEditor::topRect() const {
  const QRectF side = sideRect();
  return QRectF(side.left(), side.bottom() + 42, side.width(), height() - side.bottom() - 70);
}

QPointF SplineEditor::toSide(double y, double z) const {
  const QRectF r = sideRect();
  return {r.left() + (y + half_y_) / (2 * half_y_) * r.width(),
          r.bottom() - (z - kZMin) / (z_max_ - kZMin) * r.height()};
}
QPointF SplineEditor::toTop(double y, double x) const {
  const QRectF r = topRect();
  return {r.left() + (y + half_y_) / (2 * half_y_) * r.width(),
          r.bottom() - (x - kXMin) / (kXMax - kXMin) * r.height()};
}
QPointF SplineEditor::fromSide(const QPointF& p) const {
  const QRectF r = sideRect();
  return {-half_y_ + (p.x() - r.left()) / r.width() * (2 * half_y_),
          kZMin + (r.bottom() - p.y()) / r.height() * (z_max_ - kZMin)};
}
QPointF SplineEditor::fromTop(const QPointF& p) const {
  const QRectF r = topRect();
  return {-half_y_ + (p.x() - r.left()) / r.width() * (2 * half_y_),
          kXMin + (r.bottom() - p.y()) / r.height() * (kXMax - kXMin)};
}

std::vector<QPointF> SplineEditor::sidePoints() const {
  std::vector<QPointF> points;
  if (const auto* g = std::get_if<HighLevelGait>(&gait_)) {
    for (const auto& p : highLevelControlPoints(*g)) {
      points.emplace_back(p.y(), p.z());
    }
    return points;
  }
  const auto& g = std::get<VariableComplexityGait>(gait_);
  points = {{g.ground_front_y_mm, 0.0},
            {g.ground_back_y_mm, 0.0},
            {g.air1_mm.y(), g.air1_mm.z()},
            {g.air2_mm.y(), g.air2_mm.z()},
            {g.air3_mm.y(), g.air3_mm.z()}};
  return points;
}

std::vector<double> SplineEditor::pointX() const {
  if (std::holds_alternative<HighLevelGait>(gait_)) {
    return std::vector<double>(5, 0.0);
  }
  const auto& g = std::get<VariableComplexityGait>(gait_);
  return {0.0, 0.0, g.air1_mm.x(), g.air2_mm.x(), g.air3_mm.x()};
}

QPointF SplineEditor::sideViewPosition(int point) const {
  const auto points = sidePoints();
  return toSide(points[point].x(), points[point].y());
}

void SplineEditor::moveSidePoint(int point, const QPointF& yz) {
  limit_note_.clear();
  const double y = yz.x();
  const double z = yz.y();
  if (auto* g = std::get_if<HighLevelGait>(&gait_)) {
    switch (point) {
      case 0:
        g->step_length_mm = clampField("step_length_mm", -1, 2 * y);
        break;
      case 1:
        g->step_length_mm = clampField("step_length_mm", -1, -2 * y);
        break;
      case 2:
        g->step_height_mm = clampField("step_height_mm", -1, 1.5 * z);
        g->step_length_mm = clampField("step_length_mm", -1, -2 * y);
        break;
      case 3:
        g->step_height_mm = clampField("step_height_mm", -1, z);
        break;
      case 4:
        g->step_smoothing_mm =
            clampField("step_smoothing_mm", -1, y - g->step_length_mm / 2);
        g->step_height_mm = clampField("step_height_mm", -1, 4 * z);
        break;
    }
  } else {
    auto& vc = std::get<VariableComplexityGait>(gait_);
    switch (point) {
      case 0:
        vc.ground_front_y_mm = clampField("ground_front_y_mm", -1, y);
        break;
      case 1:
        vc.ground_back_y_mm = clampField("ground_back_y_mm", -1, y);
        break;
      default: {
        Eigen::Vector3d& air = point == 2 ? vc.air1_mm : point == 3 ? vc.air2_mm : vc.air3_mm;
        const char* key = point == 2 ? "air1_mm" : point == 3 ? "air2_mm" : "air3_mm";
        air.y() = clampField(key, 1, y);
        air.z() = clampField(key, 2, z);
      }
    }
  }
  update();
  emit gaitEdited(gait_);
}

void SplineEditor::moveTopPoint(int point, double x) {
  auto* g = std::get_if<VariableComplexityGait>(&gait_);
  if (g == nullptr || point < 2) {
    return;  // the high-level path and the ground points stay at x = 0
  }
  limit_note_.clear();
  Eigen::Vector3d& air = point == 2 ? g->air1_mm : point == 3 ? g->air2_mm : g->air3_mm;
  air.x() = clampField(point == 2 ? "air1_mm" : point == 3 ? "air2_mm" : "air3_mm", 0, x);
  update();
  emit gaitEdited(gait_);
}

void SplineEditor::paintEvent(QPaintEvent*) {
  QPainter p(this);
  p.setRenderHint(QPainter::Antialiasing);
  p.fillRect(rect(), QColor(250, 250, 250));
  for (const QRectF& r : {sideRect(), topRect()}) {
    p.setPen(QColor(200, 200, 200));
    p.setBrush(Qt::white);
    p.drawRect(r);
  }
  p.setPen(QColor(60, 60, 60));
  p.drawText(QPointF(sideRect().left(), sideRect().top() - 6),
             tr("Side view (y forward, z up, mm)"));
  p.drawText(QPointF(topRect().left(), topRect().top() - 6),
             tr("Top view (y forward, x inwards, mm)"));

  // Ground line and axes.
  p.setPen(QPen(QColor(120, 90, 60), 2));
  p.drawLine(toSide(-half_y_, 0), toSide(half_y_, 0));
  p.setPen(QPen(QColor(210, 210, 210), 1, Qt::DotLine));
  p.drawLine(toTop(-half_y_, 0), toTop(half_y_, 0));
  p.drawLine(toSide(0, kZMin), toSide(0, z_max_));
  p.setPen(QColor(130, 130, 130));
  const int y_step = half_y_ > 300 ? 200 : 100;
  for (int y = -int(half_y_); y <= int(half_y_); y += y_step) {
    p.drawText(toSide(y, kZMin) + QPointF(-10, 14), QString::number(y));
  }
  for (int z = 0; z <= int(z_max_) - 10; z += 40) {
    p.drawText(toSide(-half_y_, z) + QPointF(-34, 4), QString::number(z));
  }

  // Complexity windows of the variable-complexity controller's points.
  if (std::holds_alternative<VariableComplexityGait>(gait_)) {
    using namespace complexity_ranges;
    const ComplexityRange ys[5] = {kGroundFrontY, kGroundBackY, kAir1Y, kAir2Y, kAir3Y};
    const ComplexityRange zs[3] = {kAir1Z, kAir2Z, kAir3Z};
    p.setPen(QPen(QColor(60, 120, 200, 160), 1, Qt::DashLine));
    p.setBrush(QColor(60, 120, 200, 25));
    for (int i = 0; i < 5; ++i) {
      const auto wy = complexityWindow(ys[i], complexity_);
      const auto wz = i < 2 ? ComplexityWindow{-3, 3} : complexityWindow(zs[i - 2], complexity_);
      p.drawRect(QRectF(toSide(wy.lo, wz.hi), toSide(wy.hi, wz.lo)));
      if (i >= 2) {
        const auto wx = complexityWindow(kAirX, complexity_);
        p.drawRect(QRectF(toTop(wy.lo, wx.hi + 1), toTop(wy.hi, wx.lo - 1)));
      }
    }
  }

  // The loop, sampled over one period: stance solid, swing dashed; clamped parts as the robot
  // would move them.
  // The path's shape does not depend on the lift duration, only its timing: the shares shown are
  // those the robot walks.
  const FootPath path = makeFootPath(gait_, fixed_lift_duration_);
  const int n = 240;
  const double ground_fraction = 1.0 - path.liftDuration();
  QPainterPath stance_side, swing_side, stance_top, swing_top;
  bool first_stance = true, first_swing = true;
  for (int i = 0; i <= n; ++i) {
    const double phase = std::min(double(i) / n, 0.999999);
    Eigen::Vector3d q = path.atLegPhase(phase);
    q.z() = std::max(q.z(), 0.0);
    const bool stance = phase < ground_fraction;
    QPainterPath& side = stance ? stance_side : swing_side;
    QPainterPath& top = stance ? stance_top : swing_top;
    bool& first = stance ? first_stance : first_swing;
    if (first) {
      side.moveTo(toSide(q.y(), q.z()));
      top.moveTo(toTop(q.y(), q.x()));
      first = false;
    } else {
      side.lineTo(toSide(q.y(), q.z()));
      top.lineTo(toTop(q.y(), q.x()));
    }
  }
  p.setBrush(Qt::NoBrush);
  p.setPen(QPen(QColor(30, 140, 60), 3));
  p.drawPath(stance_side);
  p.drawPath(stance_top);
  p.setPen(QPen(QColor(200, 110, 20), 2.5, Qt::DashLine));
  p.drawPath(swing_side);
  p.drawPath(swing_top);
  p.setPen(QColor(90, 90, 90));
  p.drawText(QPointF(sideRect().right() - 190, sideRect().top() + 16),
             tr("stance %1 %  swing %2 %")
                 .arg(ground_fraction * 100, 0, 'f', 0)
                 .arg((1 - ground_fraction) * 100, 0, 'f', 0));

  // Control points.
  const auto points = sidePoints();
  const auto xs = pointX();
  for (int i = 0; i < static_cast<int>(points.size()); ++i) {
    const bool bad = std::find(problems_.begin(), problems_.end(), i) != problems_.end();
    p.setPen(QPen(Qt::black, 1.5));
    p.setBrush(bad ? QColor(220, 40, 40) : QColor(40, 100, 220));
    p.drawEllipse(toSide(points[i].x(), points[i].y()), 6, 6);
    p.drawEllipse(toTop(points[i].x(), xs[i]), 5, 5);
    p.setPen(QColor(40, 40, 40));
    p.drawText(toSide(points[i].x(), points[i].y()) + QPointF(8, -8),
               std::holds_alternative<HighLevelGait>(gait_)
                   ? QString("P%1").arg(i)
                   : QStringList{"front", "back", "air 1", "air 2", "air 3"}[i]);
  }
  if (dragging_ && !limit_note_.isEmpty()) {
    const QPointF at = toSide(points[*dragging_].x(), points[*dragging_].y());
    p.setPen(QColor(200, 40, 40));
    p.drawText(QRectF(sideRect().left() + 4, std::max(sideRect().top() + 2, at.y() - 30),
                      sideRect().width() - 8, 18),
               Qt::AlignHCenter, limit_note_);
  }
}

void SplineEditor::mousePressEvent(QMouseEvent* event) {
  const auto points = sidePoints();
  const auto xs = pointX();
  for (int i = 0; i < static_cast<int>(points.size()); ++i) {
    if (QLineF(event->pos(), toSide(points[i].x(), points[i].y())).length() < 10) {
      dragging_ = i;
      dragging_top_ = false;
    } else if (QLineF(event->pos(), toTop(points[i].x(), xs[i])).length() < 10) {
      dragging_ = i;
      dragging_top_ = true;
    }
  }
  before_drag_ = gait_;
}

void SplineEditor::mouseMoveEvent(QMouseEvent* event) {
  if (!dragging_) {
    return;
  }
  if (dragging_top_) {
    moveTopPoint(*dragging_, fromTop(event->pos()).y());
  } else {
    moveSidePoint(*dragging_, fromSide(event->pos()));
  }
}

void SplineEditor::mouseReleaseEvent(QMouseEvent*) {
  if (dragging_ && !(before_drag_ == gait_)) {
    emit editFinished(before_drag_, gait_);
  }
  dragging_.reset();
  limit_note_.clear();
  fitView();
  update();
}

}  // namespace dyret
