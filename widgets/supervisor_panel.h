#pragma once

#include <QDateTime>
#include <QWidget>
#include <array>
#include <vector>

#include "engine/eval/robot_backend.h"
#include "engine/hw/operator.h"
#include "engine/model/morphology.h"

class QDoubleSpinBox;
class QFrame;
class QLabel;
class QLineEdit;
class QPushButton;
class QScrollArea;
class QShortcut;
class QTableWidget;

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

/// The operator's panel of a supervised run on the robot. A fixed safety bar on top (the step in
/// large type and the E-STOP, never scrolled, in the same place in every state) and below it, in
/// a scroll area: what to do next, large buttons with shortcuts (Ready Return, Fell F, Retry R,
/// Score as fallen S, Discard D, Resume U, E-stop Escape), the operator's note, the link line,
/// the cooldown line, servo temperatures and voltages, leg lengths commanded vs measured, IMU
/// attitude, time per evaluation, and the event log (the gate events the run file records). It
/// only shows and forwards: whoever owns the run answers.
class SupervisorPanel : public QWidget {
  Q_OBJECT

 public:
  /// The question the run waits for (PanelOperator::Question's values).
  enum Question { kNone = 0, kReady = 1, kFall = 2, kProblem = 3, kDistance = 4 };

  explicit SupervisorPanel(QWidget* parent = nullptr);

  /// Puts the robot's connection form at the top of the scrolled part.
  void setConnectionControls(QWidget* controls);
  void setRunning(bool running);
  void setStep(const QString& step, const QString& instruction);
  void ask(int question, const QString& what);
  void showReading(const SupervisedReading& reading);
  void setLinkStatus(const QString& status, bool ok);
  /// With a pose stream the distance is measured; without one the operator enters it.
  void setPoseStreamConfigured(bool configured);
  /// What failed (a port that does not open, a refused start), in the panel in red.
  void showFailure(const QString& text);
  /// One event as the run file records it (time, kind, reason), newest first.
  void addEvent(const QDateTime& at, const QString& kind, const QString& text);
  /// The E-STOP was pressed: "EMERGENCY STOPPED: torque off" stays until acknowledged.
  void setEmergencyStopped();
  bool emergencyStopped() const { return emergency_stopped_; }

  Question question() const { return question_; }
  QString stepText() const;
  QString linkText() const;
  QString cooldownText() const;
  QString failureText() const;
  QString noteConfirmation() const;
  int eventCount() const;
  int readingsShown() const { return readings_shown_; }
  QPushButton* button(const QString& name) const;
  QPushButton* emergencyStopButton() const { return estop_; }
  QLineEdit* noteField() const;
  QPushButton* noteButton() const { return note_ok_; }
  QWidget* distanceRow() const { return distance_row_; }

 signals:
  void answered(const dyret::hw::OperatorAnswer& answer);
  void fellPressed();
  void emergencyStopPressed();
  /// The operator has seen the emergency stop and takes the robot back.
  void emergencyStopAcknowledged();
  /// The operator's note for the evaluation in progress.
  void noteAdded(const QString& text);

 private:
  void answer(const hw::OperatorAnswer& answer);
  void attachNote();
  void updateButtons();
  void showHeader(const QString& text, const QString& style);

  QFrame* header_;
  QLabel* step_;
  QPushButton* estop_;
  QScrollArea* scroll_;
  QWidget* body_;
  QLabel* failure_;
  QLabel* instruction_;
  QLabel* question_text_;
  QPushButton* acknowledge_;
  QPushButton* ready_;
  QPushButton* fell_;
  QPushButton* retry_;
  QPushButton* fallen_;
  QPushButton* discard_;
  QPushButton* resume_;
  QWidget* distance_row_;
  QDoubleSpinBox* distance_;
  QPushButton* distance_ok_;
  QLineEdit* note_;
  QPushButton* note_ok_;
  QLabel* note_confirmation_;
  std::array<QLabel*, 12> servos_{};
  std::array<QLabel*, 4> legs_{};
  QLabel* imu_;
  QLabel* link_;
  QLabel* cooldown_;
  QLabel* timing_;
  QTableWidget* events_;
  std::vector<QShortcut*> shortcuts_;
  Question question_{kNone};
  bool running_{false};
  bool emergency_stopped_{false};
  bool link_lost_{false};
  QDateTime link_lost_since_;
  QString step_text_;
  int readings_shown_{0};
};

}  // namespace dyret
