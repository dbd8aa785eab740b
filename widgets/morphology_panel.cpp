#include "widgets/morphology_panel.h"

#include <QCheckBox>
#include <QGridLayout>
#include <QLabel>
#include <QSlider>
#include <QVBoxLayout>
#include <algorithm>
#include <cmath>

namespace dyret {

MorphologyPanel::MorphologyPanel(const MorphologyLimits& limits, QWidget* parent)
    : QWidget(parent),
      limits_(limits),
      per_leg_(new QCheckBox(tr("Per leg"), this)),
      transition_(new QLabel(this)) {
  auto* layout = new QVBoxLayout(this);
  layout->addWidget(per_leg_);
  auto* grid = new QGridLayout;
  const char* legs[] = {"FL", "FR", "BR", "BL"};
  for (int leg = 0; leg < 4; ++leg) {
    for (int part = 0; part < 2; ++part) {
      auto* slider = new QSlider(Qt::Horizontal, this);
      const ExtensionRange& range = part == 0 ? limits_.femur : limits_.tibia;
      slider->setRange(int(range.min_mm * 10), int(range.max_mm * 10));
      slider->setObjectName(QString("%1_%2").arg(legs[leg]).arg(part == 0 ? "femur" : "tibia"));
      auto* value = new QLabel("0.0 mm", this);
      value->setMinimumWidth(60);
      const int row = leg * 2 + part;
      grid->addWidget(new QLabel(leg == 0 && !per_leg_->isChecked()
                                     ? (part == 0 ? tr("Femur") : tr("Tibia"))
                                     : QString("%1 %2").arg(legs[leg]).arg(part == 0 ? tr("femur")
                                                                                     : tr("tibia")),
                                 this),
                      row, 0);
      grid->addWidget(slider, row, 1);
      grid->addWidget(value, row, 2);
      sliders_[leg][part] = slider;
      values_[leg][part] = value;
      connect(slider, &QSlider::valueChanged, this, [this, leg, part](int v) {
        if (!updating_) {
          edited(leg, part, v);
        }
      });
      // Rows of legs 1-3 only show per leg.
      if (leg > 0) {
        for (QWidget* w : {static_cast<QWidget*>(slider), static_cast<QWidget*>(value),
                           grid->itemAtPosition(row, 0)->widget()}) {
          w->setVisible(false);
        }
      }
    }
  }
  layout->addLayout(grid);
  layout->addWidget(transition_);
  layout->addStretch(1);
  connect(per_leg_, &QCheckBox::toggled, this, [this, grid](bool per_leg) {
    for (int leg = 1; leg < 4; ++leg) {
      for (int part = 0; part < 2; ++part) {
        const int row = leg * 2 + part;
        for (int column = 0; column < 3; ++column) {
          grid->itemAtPosition(row, column)->widget()->setVisible(per_leg);
        }
      }
    }
    if (!per_leg) {
      edited(0, 0, sliders_[0][0]->value());  // all legs follow FL again
      edited(0, 1, sliders_[0][1]->value());
    }
  });
  setMorphology(Morphology{});
}

void MorphologyPanel::setMorphology(const Morphology& morphology) {
  morphology_ = morphology;
  updating_ = true;
  for (Leg leg : kAllLegs) {
    const auto& e = morphology.leg(leg);
    sliders_[legIndex(leg)][0]->setValue(int(std::lround(e.femur_mm * 10)));
    sliders_[legIndex(leg)][1]->setValue(int(std::lround(e.tibia_mm * 10)));
    values_[legIndex(leg)][0]->setText(QString("%1 mm").arg(e.femur_mm, 0, 'f', 1));
    values_[legIndex(leg)][1]->setText(QString("%1 mm").arg(e.tibia_mm, 0, 'f', 1));
  }
  updating_ = false;
  updateTransition();
}

void MorphologyPanel::setMeasured(const std::array<LegExtension, 4>& measured,
                                  std::optional<double> time_s) {
  measured_ = measured;
  if (time_s) {
    if (!speed_reference_time_s_ || *time_s < *speed_reference_time_s_) {
      speed_reference_time_s_ = time_s;  // the first reading, or a new run's clock
      speed_reference_ = measured;
    } else if (*time_s - *speed_reference_time_s_ >= 0.5) {
      double moved = 0.0;
      for (std::size_t l = 0; l < 4; ++l) {
        moved = std::max({moved, std::abs(measured[l].femur_mm - speed_reference_[l].femur_mm),
                          std::abs(measured[l].tibia_mm - speed_reference_[l].tibia_mm)});
      }
      if (moved > 0.1) {  // the legs moved: that is how fast they go
        actuator_speed_mm_per_s_ = moved / (*time_s - *speed_reference_time_s_);
      }
      speed_reference_time_s_ = time_s;
      speed_reference_ = measured;
    }
  }
  updateTransition();
}

void MorphologyPanel::setLimits(const MorphologyLimits& limits) {
  limits_ = limits;
  updating_ = true;
  for (auto& leg : sliders_) {
    for (int part = 0; part < 2; ++part) {
      const ExtensionRange& range = part == 0 ? limits_.femur : limits_.tibia;
      leg[std::size_t(part)]->setRange(int(range.min_mm * 10), int(range.max_mm * 10));
    }
  }
  updating_ = false;
  // Lengths beyond the new ranges come back inside them.
  std::array<LegExtension, 4> legs = morphology_.legs();
  for (LegExtension& e : legs) {
    e.femur_mm = std::clamp(e.femur_mm, limits_.femur.min_mm, limits_.femur.max_mm);
    e.tibia_mm = std::clamp(e.tibia_mm, limits_.tibia.min_mm, limits_.tibia.max_mm);
  }
  setMorphology(Morphology::perLeg(legs, limits_));
}

QString MorphologyPanel::transitionText() const {
  return transition_->text();
}

void MorphologyPanel::setActuatorSpeed(double mm_per_s) {
  actuator_speed_mm_per_s_ = mm_per_s;
  updateTransition();
}

void MorphologyPanel::edited(int leg, int part, int value) {
  last_edited_ = sliders_[leg][part]->objectName();
  std::array<LegExtension, 4> legs = morphology_.legs();
  const double mm = value / 10.0;
  for (int l = 0; l < 4; ++l) {
    if (l == leg || !per_leg_->isChecked()) {
      (part == 0 ? legs[l].femur_mm : legs[l].tibia_mm) = mm;
    }
  }
  setMorphology(Morphology::perLeg(legs, limits_));
  emit morphologyChanged(morphology_);
}

void MorphologyPanel::updateTransition() {
  double longest = 0.0;
  for (Leg leg : kAllLegs) {
    longest = std::max(
        {longest, std::abs(morphology_.leg(leg).femur_mm - measured_[legIndex(leg)].femur_mm),
         std::abs(morphology_.leg(leg).tibia_mm - measured_[legIndex(leg)].tibia_mm)});
  }
  const double speed = std::max(actuator_speed_mm_per_s_, 1e-3);
  transition_->setText(longest < 0.5 ? tr("Leg lengths reached")
                                     : tr("Transition on the robot: about %1 s at %2 mm/s")
                                           .arg(longest / speed, 0, 'f', 1)
                                           .arg(speed, 0, 'f', 0));
}

}  // namespace dyret
