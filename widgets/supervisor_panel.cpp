#include "widgets/supervisor_panel.h"

#include <QDoubleSpinBox>
#include <QGridLayout>
#include <QGroupBox>
#include <QHBoxLayout>
#include <QLabel>
#include <QLineEdit>
#include <QPushButton>
#include <QShortcut>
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

}  // namespace

SupervisorPanel::SupervisorPanel(QWidget* parent)
    : QWidget(parent),
      step_(new QLabel(tr("Not connected"), this)),
      instruction_(new QLabel(this)),
      question_text_(new QLabel(this)),
      ready_(bigButton(tr("Ready"), tr("Return"), this)),
      fell_(bigButton(tr("Fell"), "F", this)),
      retry_(bigButton(tr("Retry"), "R", this)),
      fallen_(bigButton(tr("Score as fallen"), "S", this)),
      discard_(bigButton(tr("Discard"), "D", this)),
      resume_(bigButton(tr("Resume"), "U", this)),
      estop_(bigButton(tr("E-STOP"), tr("Esc"), this)),
      distance_(new QDoubleSpinBox(this)),
      distance_ok_(new QPushButton(tr("Distance walked"), this)),
      note_(new QLineEdit(this)),
      note_ok_(new QPushButton(tr("Attach note"), this)),
      imu_(new QLabel(this)),
      link_(new QLabel(this)),
      timing_(new QLabel(this)) {
  QFont big = step_->font();
  big.setPointSizeF(big.pointSizeF() * 1.6);
  big.setBold(true);
  step_->setFont(big);
  QFont medium = instruction_->font();
  medium.setPointSizeF(medium.pointSizeF() * 1.25);
  instruction_->setFont(medium);
  instruction_->setWordWrap(true);
  question_text_->setWordWrap(true);
  question_text_->setStyleSheet("color: #b9770e;");
  estop_->setStyleSheet("QPushButton { background: #c0392b; color: white; }");
  distance_->setRange(0.0, 99.9);
  distance_->setDecimals(2);
  distance_->setSuffix(" m");

  auto* layout = new QVBoxLayout(this);
  layout->addWidget(step_);
  layout->addWidget(instruction_);
  layout->addWidget(question_text_);
  auto* buttons = new QHBoxLayout;
  for (QPushButton* b : {ready_, fell_, retry_, fallen_, discard_, resume_})
    buttons->addWidget(b);
  buttons->addStretch(1);
  buttons->addWidget(estop_);
  layout->addLayout(buttons);
  auto* distance_row = new QHBoxLayout;
  distance_row->addWidget(new QLabel(tr("No pose stream: measured distance"), this));
  distance_row->addWidget(distance_);
  distance_row->addWidget(distance_ok_);
  distance_row->addStretch(1);
  layout->addLayout(distance_row);
  auto* note_row = new QHBoxLayout;
  note_->setPlaceholderText(tr("A note on this evaluation (slipped on the tape, ...)"));
  note_row->addWidget(note_, 1);
  note_row->addWidget(note_ok_);
  layout->addLayout(note_row);

  auto* servo_box = new QGroupBox(tr("Servos (temperature, voltage)"), this);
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
  auto* legs_box = new QGroupBox(tr("Leg lengths femur/tibia, measured (commanded) mm"), this);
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
  status->addWidget(link_);
  status->addWidget(timing_);
  status->addStretch(1);
  readouts->addLayout(status, 1);
  layout->addLayout(readouts);
  layout->addStretch(1);

  using Answer = hw::OperatorAnswer;
  connect(ready_, &QPushButton::clicked, this, [this] { answer({Answer::Kind::kReady}); });
  connect(retry_, &QPushButton::clicked, this, [this] { answer({Answer::Kind::kRetry}); });
  connect(fallen_, &QPushButton::clicked, this,
          [this] { answer({Answer::Kind::kScoreAsFallen}); });
  connect(discard_, &QPushButton::clicked, this, [this] { answer({Answer::Kind::kDiscard}); });
  connect(resume_, &QPushButton::clicked, this, [this] { answer({Answer::Kind::kResume}); });
  connect(distance_ok_, &QPushButton::clicked, this,
          [this] { answer({Answer::Kind::kDistance, distance_->value()}); });
  connect(fell_, &QPushButton::clicked, this, &SupervisorPanel::fellPressed);
  const auto attach = [this] {
    if (!note_->text().trimmed().isEmpty() && running_) {
      emit noteAdded(note_->text().trimmed());
      note_->clear();
    }
  };
  connect(note_ok_, &QPushButton::clicked, this, attach);

  connect(estop_, &QPushButton::clicked, this, &SupervisorPanel::emergencyStopPressed);
  // Shortcuts work anywhere in the window: the operator's eyes are on the robot.
  const auto shortcut = [this](const QKeySequence& key, QPushButton* b) {
    auto* s = new QShortcut(key, this);
    s->setContext(Qt::WindowShortcut);
    connect(s, &QShortcut::activated, b, [this, b] {
      // Typing a note is not pressing buttons (the E-stop works always).
      if (note_->hasFocus() && b != estop_)
        return;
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
  setLinkStatus(tr("not connected"), false);
  updateButtons();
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

void SupervisorPanel::setRunning(bool running) {
  running_ = running;
  if (!running) {
    question_ = kNone;
    question_text_->clear();
  }
  updateButtons();
}

void SupervisorPanel::setStep(const QString& step, const QString& instruction) {
  step_->setText(step);
  instruction_->setText(instruction);
}

void SupervisorPanel::ask(int question, const QString& what) {
  question_ = Question(question);
  static const char* prompts[] = {
      "", "Is the robot at the start line? Ready when it is.",
      "It fell. Reset the robot, then Retry, Score as fallen or Discard.",
      "Paused. Fix the problem, then Resume.", "Measure the distance walked and enter it."};
  question_text_->setText(QString("%1\n%2").arg(tr(prompts[std::clamp(question, 0, 4)]), what));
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

void SupervisorPanel::updateButtons() {
  ready_->setEnabled(question_ == kReady);
  retry_->setEnabled(question_ == kFall);
  fallen_->setEnabled(question_ == kFall);
  discard_->setEnabled(question_ == kFall);
  resume_->setEnabled(question_ == kProblem);
  distance_->setEnabled(question_ == kDistance);
  distance_ok_->setEnabled(question_ == kDistance);
  fell_->setEnabled(running_ && question_ == kNone);
  estop_->setEnabled(running_);
  note_ok_->setEnabled(running_);
}

void SupervisorPanel::setLinkStatus(const QString& status, bool ok) {
  link_->setText(tr("Link: %1").arg(status));
  link_->setStyleSheet(ok ? "color: #1e8449;" : "color: #c0392b;");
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
  setLinkStatus(tr("servo bus, actuator board, IMU answering"), true);
  ++readings_shown_;
}

}  // namespace dyret
