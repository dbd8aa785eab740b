#include "widgets/feasibility_panel.h"

#include <QFormLayout>
#include <QLabel>

namespace dyret {

namespace {
// 0 ok, 1 warning, 2 problem; `why` explains a warning or a problem in place (and as a tooltip).
void paint(QLabel* label, const QString& text, int level, const QString& why = {}) {
  label->setText(level > 0 && !why.isEmpty()
                     ? QString("%1<br><small>%2</small>").arg(text.toHtmlEscaped(), why.toHtmlEscaped())
                     : text.toHtmlEscaped());
  label->setToolTip(why);
  label->setWordWrap(true);
  label->setStyleSheet(level == 0   ? "color: #1f7a1f;"
                       : level == 1 ? "color: #b07000;"
                                    : "color: #c02020; font-weight: bold;");
}
}  // namespace

FeasibilityPanel::FeasibilityPanel(QWidget* parent)
    : QWidget(parent),
      reach_(new QLabel(this)),
      limits_(new QLabel(this)),
      speed_(new QLabel(this)) {
  auto* layout = new QFormLayout(this);
  layout->addRow(tr("Reachable"), reach_);
  layout->addRow(tr("Joint limits"), limits_);
  const QString names[3] = {tr("Coxa speed"), tr("Femur speed"), tr("Tibia speed")};
  for (int j = 0; j < 3; ++j) {
    joints_[j] = new QLabel(this);
    layout->addRow(names[j], joints_[j]);
  }
  layout->addRow(tr("Theoretical speed"), speed_);
  reach_->setObjectName("reachable");
}

void FeasibilityPanel::showAnalysis(const GaitAnalysis& a) {
  if (a.reachable) {
    paint(reach_, tr("every foot target, whole period"), 0);
  } else {
    const auto& u = *a.first_unreachable;
    paint(reach_,
          tr("NO: leg %1 at phase %2 (%3 samples)")
              .arg(QString::fromUtf8(legCode(u.leg).data(), 2))
              .arg(u.gait_phase, 0, 'f', 2)
              .arg(a.unreachable_samples),
          2, tr("The leg cannot reach this foot target: lower the step, or lengthen the legs."));
  }
  paint(limits_,
        a.within_joint_limits
            ? tr("within ±%1 rad").arg(a.joint_limit_rad)
            : tr("beyond ±%1 rad (peak %2)")
                  .arg(a.joint_limit_rad)
                  .arg(*std::max_element(a.peak_abs_angle_rad.begin(), a.peak_abs_angle_rad.end()),
                       0, 'f', 2),
        a.within_joint_limits ? 0 : 1,
        tr("Beyond the URDF's joint range; the robot's own controller sends such angles too, so "
           "this is a warning, not a refusal."));
  for (int j = 0; j < 3; ++j) {
    const double peak = a.peak_rpm[j];
    paint(joints_[j],
          tr("%1 rpm (guideline %2, servo %3)")
              .arg(peak, 0, 'f', 1)
              .arg(a.guideline_rpm)
              .arg(a.servo_limit_rpm[j], 0, 'f', 0),
          peak > a.servo_limit_rpm[j] ? 2
          : peak > a.guideline_rpm    ? 1
                                      : 0,
          peak > a.servo_limit_rpm[j]
              ? tr("Faster than the servo turns with no load at %1 V: the robot cannot follow; "
                   "lower step length or frequency.")
                    .arg(a.voltage_v, 0, 'f', 1)
              : tr("Over the %1 rpm the thesis' hand-designed gaits kept to (a margin for "
                   "load); allowed.")
                    .arg(a.guideline_rpm));
  }
  paint(speed_,
        tr("%1 m/min (cap %2); %3 if no foot slips")
            .arg(a.theoretical_speed_m_per_min, 0, 'f', 2)
            .arg(a.speed_cap_m_per_min)
            .arg(a.stance_speed_m_per_min, 0, 'f', 2),
        a.within_speed_cap ? 0 : 2,
        a.within_speed_cap
            ? tr("Step length x frequency; the second figure is the body's speed with every "
                 "foot on the ground holding still (the stroke over the time on the ground).")
            : tr("Step length x frequency above the experiments' 10 m/min cap."));
}

QString FeasibilityPanel::summary() const {
  return reach_->text() + " | " + speed_->text();
}

}  // namespace dyret
