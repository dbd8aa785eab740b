#pragma once

#include <QWidget>

class QLabel;
class QTableWidget;

namespace dyret {
class RobotModel;
class Morphology;

/// Shows a robot description: its name, mass and, per leg, the joints and the link lengths at a
/// morphology.
class RobotSummaryWidget : public QWidget {
  Q_OBJECT

 public:
  explicit RobotSummaryWidget(QWidget* parent = nullptr);

  void showRobot(const RobotModel& model, const Morphology& morphology, const QString& source);
  QString robotName() const;

 private:
  QLabel* title_;
  QLabel* details_;
  QTableWidget* legs_;
};

}  // namespace dyret
