#include "widgets/supervisor_panel.h"

#include <QDoubleSpinBox>
#include <QFrame>
#include <QGridLayout>
#include <QGroupBox>
#include <QHBoxLayout>
#include <QHeaderView>
#include <QLabel>
#include <QLineEdit>
#include <QPushButton>
#include <QScrollArea>
#include <QShortcut>
#include <QTableWidget>
#include <QVBoxLayout>
#include <algorithm>
#include <cmath>

namespace dyret {

namespace {

QPushButton* bigButton(const QString& text, const QString& key, QWidget* parent) {
  auto* b = new QPushButton(text + "\n(" + key + ")", parent);
  b->setObjectName(text);
  b->setMinimumSize(110, 56);
  QFont f = b->font();
  f.setPointSizeF(f.pointSizeF() * 1.2);
  f.setBold(true);
  b->setFont(f);
  return b;
}

const char* kLegNames[] = {"FL", "FR", "BR", "BL"};
const char* kJointNames[] = {"coxa", "femur", "tibia"};
constexpr int kEventRowsKept = 500;

}  // namespace

SupervisorPanel::SupervisorPanel(QWidget* parent)
    : QWidget(parent),
      header_(new QFrame(this)),
      step_(new QLabel(header_)),
      estop_(bigButton(tr("E-STOP"), tr("Esc"), header_)),
      scroll_(new QScrollArea(this)),
      body_(new QWidget),
      failure_(new QLabel(body_)),
      instruction_(new QLabel(body_)),
      question_text_(new QLabel(body_)),
      acknowledge_(new QPushButton(tr("Acknowledge emergency stop"), body_)),
      ready_(bigButton(tr("Ready"), tr("Return"), body_)),
      fell_(bigButton(tr("Fell"), "F", body_)),
      retry_(bigButton(tr("Retry"), "R", body_)),
      fallen_(bigButton(tr("Score as fallen"), "S", body_)),
      discard_(bigButton(tr("Discard"), "D", body_)),
      resume_(bigButton(tr("Resume"), "U", body_)),
      distance_row_(new QWidget(body_)),
      distance_(new QDoubleSpinBox(distance_row_)),
      distance_ok_(new QPushButton(tr("Distance walked"), distance_row_)),
      note_(new QLineEdit(body_)),
      note_ok_(new QPushButton(tr("Attach note"), body_)),
      note_confirmation_(new QLabel(body_)),
      imu_(new QLabel(body_)),
      link_(new QLabel(body_)),
      cooldown_(new QLabel(body_)),
      timing_(new QLabel(body_)),
      events_(new QTableWidget(0, 3, body_)) {
  // The safety bar: its height and the E-STOP's place do not depend on what it says.
  header_->setObjectName("safety_bar");
  header_->setFrameShape(QFrame::StyledPanel);
  header_->setFixedHeight(estop_->minimumHeight() + 16);
  QFont big = step_->font();
  big.setPointSizeF(big.pointSizeF() * 1.6);
  big.setBold(true);
  step_->setFont(big);
  step_->setSizePolicy(QSizePolicy::Ignored, QSizePolicy::Preferred);  // long text is clipped
  estop_->setFixedSize(150, estop_->minimumHeight());
  estop_->setStyleSheet(
      "QPushButton { background: #c0392b; color: white; }"
      "QPushButton:disabled { background: #d98880; color: #fdfefe; }");
  auto* header_row = new QHBoxLayout(header_);
  header_row->setContentsMargins(8, 4, 8, 4);
  header_row->addWidget(step_, 1);
  header_row->addWidget(estop_, 0, Qt::AlignRight | Qt::AlignVCenter);

  QFont medium = instruction_->font();
  medium.setPointSizeF(medium.pointSizeF() * 1.25);
  instruction_->setFont(medium);
  instruction_->setWordWrap(true);
  question_text_->setWordWrap(true);
  question_text_->setStyleSheet("color: #b9770e;");
  failure_->setWordWrap(true);
  failure_->setStyleSheet("color: #c0392b; font-weight: bold;");
  failure_->setObjectName("failure");
  failure_->hide();
  acknowledge_->setObjectName("Acknowledge");
  acknowledge_->hide();
  distance_->setRange(0.0, 99.9);
  distance_->setDecimals(2);
  distance_->setSuffix(" m");
  cooldown_->setWordWrap(true);
  cooldown_->setStyleSheet("color: #b9770e; font-weight: bold;");
  cooldown_->hide();

  auto* layout = new QVBoxLayout(body_);
  layout->addWidget(failure_);
  layout->addWidget(instruction_);
  layout->addWidget(question_text_);
  layout->addWidget(acknowledge_, 0, Qt::AlignLeft);
  auto* buttons = new QHBoxLayout;
  for (QPushButton* b : {ready_, fell_, retry_, fallen_, discard_, resume_})
    buttons->addWidget(b);
  buttons->addStretch(1);
  layout->addLayout(buttons);
  auto* distance_layout = new QHBoxLayout(distance_row_);
  distance_layout->setContentsMargins(0, 0, 0, 0);
  distance_layout->addWidget(new QLabel(tr("No pose stream: measured distance"), distance_row_));
  distance_layout->addWidget(distance_);
  distance_layout->addWidget(distance_ok_);
  distance_layout->addStretch(1);
  layout->addWidget(distance_row_);
  auto* note_row = new QHBoxLayout;
  note_->setPlaceholderText(
      tr("A note on this evaluation (slipped on the tape, ...); Return attaches it"));
  note_row->addWidget(note_, 1);
  note_row->addWidget(note_ok_);
  layout->addLayout(note_row);
  note_confirmation_->setStyleSheet("color: #1e8449;");
  layout->addWidget(note_confirmation_);
  layout->addWidget(link_);
  layout->addWidget(cooldown_);

  auto* servo_box = new QGroupBox(tr("Servos (temperature, voltage)"), body_);
  auto* servo_grid = new QGridLayout(servo_box);
  for (int l = 0; l < 4; ++l) {
    servo_grid->addWidget(new QLabel(kLegNames[l], servo_box), 0, l + 1);
  }
  for (int j = 0; j < 3; ++j) {
    servo_grid->addWidget(new QLabel(kJointNames[j], servo_box), j + 1, 0);
    for (int l = 0; l < 4; ++l) {
      auto* label = new QLabel("-", servo_box);
      label->setObjectName(QString("servo%1").arg(l * 3 + j));
      servos_[std::size_t(l * 3 + j)] = label;
      servo_grid->addWidget(label, j + 1, l + 1);
    }
  }
  auto* legs_box = new QGroupBox(tr("Leg lengths femur/tibia, measured (commanded) mm"), body_);
  auto* legs_grid = new QGridLayout(legs_box);
  for (int l = 0; l < 4; ++l) {
    legs_grid->addWidget(new QLabel(kLegNames[l], legs_box), l, 0);
    legs_[std::size_t(l)] = new QLabel("-", legs_box);
    legs_grid->addWidget(legs_[std::size_t(l)], l, 1);
  }
  auto* readouts = new QHBoxLayout;
  readouts->addWidget(servo_box);
  readouts->addWidget(legs_box);
  auto* status = new QVBoxLayout;
  status->addWidget(imu_);
  status->addWidget(timing_);
  status->addStretch(1);
  readouts->addLayout(status, 1);
  layout->addLayout(readouts);

  auto* log_box = new QGroupBox(tr("Event log (as the run file records it)"), body_);
  auto* log_layout = new QVBoxLayout(log_box);
  events_->setObjectName("event_log");
  events_->setHorizontalHeaderLabels({tr("Time"), tr("Event"), tr("Reason")});
  events_->horizontalHeader()->setStretchLastSection(true);
  events_->verticalHeader()->hide();
  events_->setEditTriggers(QAbstractItemView::NoEditTriggers);
  events_->setSelectionBehavior(QAbstractItemView::SelectRows);
  events_->setMinimumHeight(140);
  log_layout->addWidget(events_);
  layout->addWidget(log_box, 1);

  scroll_->setWidget(body_);
  scroll_->setWidgetResizable(true);
  scroll_->setFrameShape(QFrame::NoFrame);
  auto* outer = new QVBoxLayout(this);
  outer->setContentsMargins(0, 0, 0, 0);
  outer->addWidget(header_);
  outer->addWidget(scroll_, 1);

  using Answer = hw::OperatorAnswer;
  connect(ready_, &QPushButton::clicked, this, [this] { answer({Answer::Kind::kReady}); });
  connect(retry_, &QPushButton::clicked, this, [this] { answer({Answer::Kind::kRetry}); });
  connect(fallen_, &QPushButton::clicked, this, [this] { answer({Answer::Kind::kScoreAsFallen}); });
  connect(discard_, &QPushButton::clicked, this, [this] { answer({Answer::Kind::kDiscard}); });
  connect(resume_, &QPushButton::clicked, this, [this] { answer({Answer::Kind::kResume}); });
  connect(distance_ok_, &QPushButton::clicked, this, [this] {
    answer({Answer::Kind::kDistance, distance_->value()});
  });
  connect(fell_, &QPushButton::clicked, this, &SupervisorPanel::fellPressed);
  connect(note_ok_, &QPushButton::clicked, this, &SupervisorPanel::attachNote);
  connect(acknowledge_, &QPushButton::clicked, this, [this] {
    emergency_stopped_ = false;
    acknowledge_->hide();
    showHeader(running_ ? step_text_ : tr("Not connected"), QString());
    updateButtons();
    emit emergencyStopAcknowledged();
  });
  connect(estop_, &QPushButton::clicked, this, &SupervisorPanel::emergencyStopPressed);
  // Shortcuts work anywhere in the window: the operator's eyes are on the robot.
  // They exist only while a robot run is on: otherwise Return and the letters belong to the
  // editor's fields (a typed value is taken with Return).
  const auto shortcut = [this](const QKeySequence& key, QPushButton* b) {
    auto* s = new QShortcut(key, this);
    // The E-stop answers in every window of the application (a floating dock is a window of
    // its own); the other keys only where the panel is.
    s->setContext(b == estop_ ? Qt::ApplicationShortcut : Qt::WindowShortcut);
    s->setEnabled(false);
    shortcuts_.push_back(s);
    connect(s, &QShortcut::activated, b, [this, b] {
      // Typing a note is not pressing buttons (the E-stop works always); Return attaches a
      // typed note, and is Ready when there is none.
      if (note_->hasFocus() && b != estop_) {
        if (b == ready_ && !note_->text().trimmed().isEmpty()) {
          attachNote();
          return;
        }
        if (b != ready_)
          return;
      }
      if (b->isEnabled())
        b->click();
    });
  };
  shortcut(Qt::Key_Return, ready_);
  shortcut(Qt::Key_Enter, ready_);
  shortcut(Qt::Key_F, fell_);
  shortcut(Qt::Key_R, retry_);
  shortcut(Qt::Key_S, fallen_);
  shortcut(Qt::Key_D, discard_);
  shortcut(Qt::Key_U, resume_);
  shortcut(Qt::Key_Escape, estop_);
  showHeader(tr("Not connected"), QString());
  setLinkStatus(tr("not connected"), false);
  setPoseStreamConfigured(false);
  updateButtons();
}

void SupervisorPanel::setConnectionControls(QWidget* controls) {
  controls->setParent(body_);
  static_cast<QVBoxLayout*>(body_->layout())->insertWidget(0, controls);
}

QLineEdit* SupervisorPanel::noteField() const {
  return note_;
}

QPushButton* SupervisorPanel::button(const QString& name) const {
  return findChild<QPushButton*>(name);
}

QString SupervisorPanel::stepText() const {
  return step_->text();
}
QString SupervisorPanel::linkText() const {
  return link_->text();
}
QString SupervisorPanel::cooldownText() const {
  return cooldown_->isHidden() ? QString() : cooldown_->text();
}
QString SupervisorPanel::failureText() const {
  return failure_->isHidden() ? QString() : failure_->text();
}
QString SupervisorPanel::noteConfirmation() const {
  return note_confirmation_->text();
}
int SupervisorPanel::eventCount() const {
  return events_->rowCount();
}

void SupervisorPanel::showHeader(const QString& text, const QString& style) {
  step_->setText(text);
  step_->setToolTip(text);
  header_->setStyleSheet(style.isEmpty() ? QString()
                                         : QString("QFrame#safety_bar { %1 }").arg(style));
  step_->setStyleSheet(style.isEmpty() ? QString() : QString("color: white;"));
}

void SupervisorPanel::setRunning(bool running) {
  running_ = running;
  if (running) {
    failure_->hide();
    note_confirmation_->clear();
  } else {
    question_ = kNone;
    question_text_->clear();
    cooldown_->hide();
    link_lost_ = false;
  }
  updateButtons();
}

void SupervisorPanel::setStep(const QString& step, const QString& instruction) {
  step_text_ = step;
  if (!emergency_stopped_) {
    const bool paused = step.startsWith("paused") || step == "cooldown";
    showHeader(step, paused ? "background: #b9770e;" : QString());
  }
  instruction_->setText(instruction);
  // While the servos rest the operator sees which one overheated and what it waits for.
  cooldown_->setVisible(step == "cooldown");
  if (step == "cooldown")
    cooldown_->setText(tr("Cooling down: %1").arg(instruction));
}

void SupervisorPanel::ask(int question, const QString& what) {
  question_ = Question(question);
  static const char* prompts[] = {
      "", "Is the robot at the start line? Ready when it is.",
      "It fell. Reset the robot, then Retry, Score as fallen or Discard.",
      "Paused. Fix the problem, then Resume.", "Measure the distance walked and enter it."};
  question_text_->setText(QString("%1\n%2").arg(tr(prompts[std::clamp(question, 0, 4)]), what));
  if (question_ == kProblem && what.contains("link")) {
    if (!link_lost_)
      link_lost_since_ = QDateTime::currentDateTime();
    link_lost_ = true;
    setLinkStatus(tr("LOST since %1: %2").arg(link_lost_since_.toString("HH:mm:ss"), what), false);
  }
  updateButtons();
}

void SupervisorPanel::answer(const hw::OperatorAnswer& answer) {
  if (question_ == kNone)
    return;
  question_ = kNone;
  question_text_->clear();
  updateButtons();
  emit answered(answer);
}

void SupervisorPanel::attachNote() {
  const QString text = note_->text().trimmed();
  if (text.isEmpty() || !running_)
    return;
  emit noteAdded(text);
  note_->clear();
  note_confirmation_->setText(
      tr("Note attached at %1: \"%2\"").arg(QTime::currentTime().toString("HH:mm:ss"), text));
}

void SupervisorPanel::updateButtons() {
  const bool live = running_ && !emergency_stopped_;
  ready_->setEnabled(live && question_ == kReady);
  retry_->setEnabled(live && question_ == kFall);
  fallen_->setEnabled(live && question_ == kFall);
  discard_->setEnabled(live && question_ == kFall);
  resume_->setEnabled(live && question_ == kProblem);
  distance_->setEnabled(live && question_ == kDistance);
  distance_ok_->setEnabled(live && question_ == kDistance);
  fell_->setEnabled(live && question_ == kNone);
  estop_->setEnabled(running_);
  note_ok_->setEnabled(live);
  for (QShortcut* s : shortcuts_)
    s->setEnabled(running_);
}

void SupervisorPanel::setLinkStatus(const QString& status, bool ok) {
  link_->setText(tr("Link: %1").arg(status));
  link_->setStyleSheet(ok ? "color: #1e8449;" : "color: #c0392b; font-weight: bold;");
}

void SupervisorPanel::setPoseStreamConfigured(bool configured) {
  distance_row_->setVisible(!configured);
}

void SupervisorPanel::showFailure(const QString& text) {
  failure_->setText(text);
  failure_->setVisible(!text.isEmpty());
}

void SupervisorPanel::addEvent(const QDateTime& at, const QString& kind, const QString& text) {
  events_->insertRow(0);
  events_->setItem(0, 0, new QTableWidgetItem(at.toString("HH:mm:ss")));
  events_->setItem(0, 1, new QTableWidgetItem(kind));
  auto* reason = new QTableWidgetItem(text);
  reason->setToolTip(text);
  events_->setItem(0, 2, reason);
  if (events_->rowCount() > kEventRowsKept)
    events_->removeRow(events_->rowCount() - 1);
}

void SupervisorPanel::setEmergencyStopped() {
  emergency_stopped_ = true;
  question_ = kNone;
  question_text_->clear();
  acknowledge_->show();
  instruction_->setText(tr("Torque is off. Make the robot safe, then acknowledge."));
  showHeader(tr("EMERGENCY STOPPED: torque off"), "background: #c0392b;");
  updateButtons();
}

void SupervisorPanel::showReading(const SupervisedReading& s) {
  const RobotReading& r = s.reading;
  for (std::size_t i = 0; i < 12; ++i) {
    const double t = r.temperature_c[i];
    servos_[i]->setText(QString("%1 °C %2 V").arg(t, 0, 'f', 0).arg(r.voltage_v[i], 0, 'f', 1));
    servos_[i]->setStyleSheet(t > 70   ? "color: #c0392b; font-weight: bold;"
                              : t > 50 ? "color: #b9770e;"
                                       : "");
  }
  for (std::size_t l = 0; l < 4; ++l) {
    const LegExtension& m = r.leg_length_mm[l];
    const LegExtension& c = s.commanded.legs()[l];
    legs_[l]->setText(QString("%1 (%2) / %3 (%4)")
                          .arg(m.femur_mm, 0, 'f', 1)
                          .arg(c.femur_mm, 0, 'f', 1)
                          .arg(m.tibia_mm, 0, 'f', 1)
                          .arg(c.tibia_mm, 0, 'f', 1));
  }
  if (!r.imu.empty()) {
    const auto& a = r.imu.back().attitude;
    imu_->setText(tr("IMU roll %1°, pitch %2°, yaw %3°")
                      .arg(a.roll_rad * 180.0 / M_PI, 0, 'f', 1)
                      .arg(a.pitch_rad * 180.0 / M_PI, 0, 'f', 1)
                      .arg(a.yaw_rad * 180.0 / M_PI, 0, 'f', 1));
  }
  const int in_generation = s.population > 0 ? s.evaluations_done % s.population : 0;
  const double to_generation_end =
      s.seconds_per_evaluation * std::max(0, s.population - in_generation);
  timing_->setText(tr("Evaluation %1 of %2; %3 s per evaluation; %4 s to the end of the "
                      "generation")
                       .arg(s.evaluations_done + 1)
                       .arg(s.evaluations_total)
                       .arg(s.seconds_per_evaluation, 0, 'f', 1)
                       .arg(to_generation_end, 0, 'f', 0));
  // A reading came through every link; while a lost link is the open question, it stays lost.
  if (!(link_lost_ && question_ == kProblem)) {
    link_lost_ = false;
    setLinkStatus(tr("servo bus, actuator board, IMU answering"), true);
  }
  ++readings_shown_;
}

}  // namespace dyret
