#pragma once

#include <QWidget>
#include <array>

#include "engine/eval/robot_backend.h"
#include "engine/hw/operator.h"
#include "engine/model/morphology.h"

class QDoubleSpinBox;
class QLabel;
class QLineEdit;
class QPushButton;

namespace dyret {

/// What the supervisor panel shows of a reading, with the run's progress.
struct SupervisedReading {
  RobotReading reading;
  Morphology commanded;
  int evaluations_done{0};
  int evaluations_total{0};
  int population{0};
  double seconds_per_evaluation{0.0};
};

/// The operator's panel of a supervised run on the robot: the current step and what to do next,
/// large buttons with shortcuts (Ready Return, Fell F, Retry R, Score as fallen S, Discard D,
/// Resume U, E-stop Escape), servo temperatures and voltages, leg lengths commanded vs measured,
/// IMU attitude, link status, time per evaluation and to the end of the generation. It only shows
/// and forwards: whoever owns the run answers.
class SupervisorPanel : public QWidget {
  Q_OBJECT

 public:
  /// The question the run waits for (PanelOperator::Question's values).
  enum Question { kNone = 0, kReady = 1, kFall = 2, kProblem = 3, kDistance = 4 };

  explicit SupervisorPanel(QWidget* parent = nullptr);

  void setRunning(bool running);
  void setStep(const QString& step, const QString& instruction);
  void ask(int question, const QString& what);
  void showReading(const SupervisedReading& reading);
  void setLinkStatus(const QString& status, bool ok);

  Question question() const { return question_; }
  QString stepText() const;
  int readingsShown() const { return readings_shown_; }
  QPushButton* button(const QString& name) const;
  QLineEdit* noteField() const;
  QPushButton* noteButton() const { return note_ok_; }

 signals:
  void answered(const dyret::hw::OperatorAnswer& answer);
  void fellPressed();
  void emergencyStopPressed();
  /// The operator's note for the evaluation in progress.
  void noteAdded(const QString& text);

 private:
  void answer(const hw::OperatorAnswer& answer);
  void updateButtons();

  QLabel* step_;
  QLabel* instruction_;
  QLabel* question_text_;
  QPushButton* ready_;
  QPushButton* fell_;
  QPushButton* retry_;
  QPushButton* fallen_;
  QPushButton* discard_;
  QPushButton* resume_;
  QPushButton* estop_;
  QDoubleSpinBox* distance_;
  QPushButton* distance_ok_;
  QLineEdit* note_;
  QPushButton* note_ok_;
  std::array<QLabel*, 12> servos_{};
  std::array<QLabel*, 4> legs_{};
  QLabel* imu_;
  QLabel* link_;
  QLabel* timing_;
  Question question_{kNone};
  bool running_{false};
  int readings_shown_{0};
};

}  // namespace dyret
