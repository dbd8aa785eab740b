#pragma once

#include <QWidget>
#include <array>

#include "engine/kinematics/gait_analysis.h"

class QLabel;

namespace dyret {

/// Live feasibility of the gait being edited: reachability over the period, peak joint speeds
/// against 25 rpm and the servo limit at the voltage, theoretical speed against 10 m/min.
class FeasibilityPanel : public QWidget {
  Q_OBJECT

 public:
  explicit FeasibilityPanel(QWidget* parent = nullptr);
  void showAnalysis(const GaitAnalysis& analysis);
  QString summary() const;

 private:
  QLabel* reach_;
  QLabel* limits_;
  std::array<QLabel*, 3> joints_{};
  QLabel* speed_;
};

}  // namespace dyret
