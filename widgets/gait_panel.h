#pragma once

#include <QWidget>
#include <set>
#include <string>
#include <vector>

#include "engine/gait/gait_params.h"

class QComboBox;
class QDoubleSpinBox;
class QSlider;
class QFormLayout;

namespace dyret {

/// Labelled slider + spin box with units for every parameter of the chosen controller, built
/// from the engine's field table; the controller choice and the complexity slider on top.
class GaitPanel : public QWidget {
  Q_OBJECT

 public:
  explicit GaitPanel(QWidget* parent = nullptr);

  /// Shows a gait without emitting gaitChanged.
  void setGait(const GaitParams& gait);
  const GaitParams& gait() const { return gait_; }
  double complexity() const;
  /// Field paths (e.g. "frequency_hz") to show in red.
  void markProblems(const std::set<std::string>& paths);
  /// The slider of a field path, for tests and scripts.
  QSlider* slider(const std::string& path) const;
  QDoubleSpinBox* spinBox(const std::string& path) const;

 signals:
  void gaitChanged(const dyret::GaitParams& gait);
  void complexityChanged(double complexity);

 private:
  void rebuild();
  void fieldEdited(std::size_t index, double value);

  GaitParams gait_{HighLevelGait{}};
  QComboBox* controller_;
  QSlider* complexity_;
  QWidget* fields_widget_;
  QFormLayout* fields_layout_;
  std::vector<QSlider*> sliders_;
  std::vector<QDoubleSpinBox*> spins_;
  bool updating_{false};
};

}  // namespace dyret
