#pragma once

#include <QWidget>
#include <optional>
#include <array>

#include "engine/model/morphology.h"

class QCheckBox;
class QLabel;
class QSlider;

namespace dyret {

/// Femur and tibia extension (mm) for all legs together or per leg, with the time the real
/// robot would need to get there at its actuators' speed.
class MorphologyPanel : public QWidget {
  Q_OBJECT

 public:
  explicit MorphologyPanel(const MorphologyLimits& limits = {}, QWidget* parent = nullptr);

  void setMorphology(const Morphology& morphology);
  const Morphology& morphology() const { return morphology_; }
  /// The leg lengths the robot has now (the transition time is counted from them). With the
  /// reading's time, legs seen moving give the actuators' speed as measured (over at least
  /// 0.5 s), which then replaces setActuatorSpeed's.
  void setMeasured(const std::array<LegExtension, 4>& measured,
                   std::optional<double> time_s = std::nullopt);
  /// Slider of leg (0-3) femur (0) or tibia (1); with "all legs", leg 0 moves all.
  QSlider* slider(int leg, int part) const { return sliders_[leg][part]; }
  QCheckBox* perLegBox() const { return per_leg_; }
  /// The leg-length ranges of another robot revision (shown lengths are clamped into them).
  void setLimits(const MorphologyLimits& limits);
  const MorphologyLimits& limits() const { return limits_; }
  /// The leg-length actuators' speed (the model's prismatic joints' velocity limit).
  void setActuatorSpeed(double mm_per_s);
  /// The slider of the last edit ("FL_femur"); every leg's when all legs move together.
  const QString& lastEditedControl() const { return last_edited_; }
  QString transitionText() const;

 signals:
  void morphologyChanged(const dyret::Morphology& morphology);

 private:
  void edited(int leg, int part, int value);
  void updateTransition();

  MorphologyLimits limits_;
  Morphology morphology_;
  std::array<LegExtension, 4> measured_{};
  QCheckBox* per_leg_;
  std::array<std::array<QSlider*, 2>, 4> sliders_{};
  std::array<std::array<QLabel*, 2>, 4> values_{};
  std::array<QWidget*, 4> rows_{};
  QLabel* transition_;
  double actuator_speed_mm_per_s_{1.0};
  std::optional<double> speed_reference_time_s_;  ///< when speed_reference_ was measured
  std::array<LegExtension, 4> speed_reference_{};
  QString last_edited_;
  bool updating_{false};
};

}  // namespace dyret
