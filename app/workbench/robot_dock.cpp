#include "app/workbench/robot_dock.h"

#include <QCheckBox>
#include <QFileDialog>
#include <QFormLayout>
#include <QHBoxLayout>
#include <QLineEdit>
#include <QMessageBox>
#include <QPushButton>
#include <QSettings>
#include <QStandardPaths>
#include <QTimer>
#include <QVBoxLayout>

#include "app/workbench/metatypes.h"
#include "app/workbench/new_run_dialog.h"
#include "app/workbench/panel_operator.h"
#include "app/workbench/robot_run_worker.h"
#include "engine/hw/robot_pose_scene.h"
#include "widgets/supervisor_panel.h"

namespace dyret {

QString RobotDock::robotRunsFolder() {
  return QStandardPaths::writableLocation(QStandardPaths::AppDataLocation) + "/robot-runs";
}

RobotDock::RobotDock(QWidget* parent)
    : QWidget(parent),
      servo_(new QLineEdit(this)),
      board_(new QLineEdit(this)),
      imu_(new QLineEdit(this)),
      pose_(new QLineEdit(this)),
      lockstep_(new QCheckBox(tr("Lockstep (an emulated robot: dyret-cli robot-emulator)"), this)),
      start_(new QPushButton(tr("New robot run..."), this)),
      resume_(new QPushButton(tr("Resume robot run..."), this)),
      stop_(new QPushButton(tr("Stop after this evaluation"), this)),
      panel_(new SupervisorPanel(this)),
      operator_(new PanelOperator),
      worker_(new RobotRunWorker(*operator_)),
      draw_timer_(new QTimer(this)) {
  registerWorkbenchMetaTypes();
  start_->setObjectName("new_robot_run");
  resume_->setObjectName("resume_robot_run");
  servo_->setPlaceholderText("/dev/dyretDynamixel");
  board_->setPlaceholderText("/dev/dyretActuatorBoard");
  imu_->setPlaceholderText("/dev/dyretImu");
  pose_->setPlaceholderText(tr("tcp://HOST:PORT (empty: you measure the distance)"));
  QSettings settings;
  servo_->setText(settings.value("robot/servo_port").toString());
  board_->setText(settings.value("robot/board_port").toString());
  imu_->setText(settings.value("robot/imu_port").toString());
  pose_->setText(settings.value("robot/pose").toString());
  auto* form = new QFormLayout;
  form->addRow(tr("Servo bus"), servo_);
  form->addRow(tr("Actuator board"), board_);
  form->addRow(tr("IMU"), imu_);
  form->addRow(tr("Pose stream"), pose_);
  form->addRow(QString(), lockstep_);
  auto* buttons = new QHBoxLayout;
  buttons->addWidget(start_);
  buttons->addWidget(resume_);
  buttons->addWidget(stop_);
  buttons->addStretch(1);
  // The connection form scrolls with the panel's body; the safety bar above it never does.
  auto* connection = new QWidget;
  auto* connection_layout = new QVBoxLayout(connection);
  connection_layout->setContentsMargins(0, 0, 0, 0);
  connection_layout->addLayout(form);
  connection_layout->addLayout(buttons);
  panel_->setConnectionControls(connection);
  auto* layout = new QVBoxLayout(this);
  layout->setContentsMargins(0, 0, 0, 0);
  layout->addWidget(panel_, 1);
  panel_->setPoseStreamConfigured(!pose_->text().trimmed().isEmpty());
  connect(pose_, &QLineEdit::textChanged, this, [this](const QString& text) {
    panel_->setPoseStreamConfigured(!text.trimmed().isEmpty());
  });

  operator_->moveToThread(&thread_);  // its signals come from the run's thread anyway
  worker_->moveToThread(&thread_);
  connect(&thread_, &QThread::finished, worker_, &QObject::deleteLater);
  thread_.start();

  connect(operator_, &PanelOperator::stepChanged, panel_, &SupervisorPanel::setStep);
  connect(operator_, &PanelOperator::asked, panel_, &SupervisorPanel::ask);
  // While the run waits for the operator no readings come: the view says why it stands still.
  connect(operator_, &PanelOperator::asked, this, [this](int question, const QString&) {
    if (question == SupervisorPanel::kFall)
      redrawWithStatus("paused: fell (reset the robot)", true);
    else if (question == SupervisorPanel::kProblem)
      redrawWithStatus("paused: problem", true);
  });
  connect(worker_, &RobotRunWorker::eventRecorded, panel_, &SupervisorPanel::addEvent);
  connect(panel_, &SupervisorPanel::answered, this, [this](const hw::OperatorAnswer& answer) {
    using Kind = hw::OperatorAnswer::Kind;
    if (answer.kind == Kind::kRetry || answer.kind == Kind::kScoreAsFallen ||
        answer.kind == Kind::kDiscard)
      worker_->clearFall();  // the fall has been answered
    operator_->answer(answer);
  });
  connect(panel_, &SupervisorPanel::fellPressed, this, [this] { worker_->signalFall(); });
  connect(panel_, &SupervisorPanel::noteAdded, this,
          [this](const QString& text) { worker_->addNote(text); });
  connect(panel_, &SupervisorPanel::emergencyStopPressed, this, [this] {
    worker_->emergencyStop();
    operator_->cancel();
    panel_->setEmergencyStopped();
    start_->setEnabled(false);
    resume_->setEnabled(false);
    redrawWithStatus("EMERGENCY STOPPED: torque off (last measured pose)", true);
    frozen_ = true;
    emit message(tr("EMERGENCY STOP: torque off"));
  });
  connect(panel_, &SupervisorPanel::emergencyStopAcknowledged, this, [this] {
    frozen_ = false;
    if (!running_) {
      start_->setEnabled(true);
      resume_->setEnabled(true);
      emit runFinished();  // the operator lets the view go back to the simulation
    }
  });
  // Ten a second is plenty for a person to read; the control loop never waits for a drawing.
  draw_timer_->setInterval(100);
  connect(draw_timer_, &QTimer::timeout, this, &RobotDock::showLatestReading);
  draw_timer_->start();
  connect(worker_, &RobotRunWorker::stopped, this,
          [this](const QString& path, bool finished, const QString& why) {
            setRunning(false);
            emit message(finished ? tr("Robot run finished: %1").arg(path)
                                  : tr("Robot run stopped (%1): %2").arg(why, path));
          });
  connect(worker_, &RobotRunWorker::failed, this, [this](const QString& text) {
    setRunning(false);
    panel_->setLinkStatus(tr("failed"), false);
    panel_->showFailure(tr("The robot run did not start or stopped: %1").arg(text));
    emit message(text);
    // Not modal: the control loop and the tests go on while it is shown.
    auto* box = new QMessageBox(QMessageBox::Warning, tr("Robot run"),
                                tr("The robot run did not start or stopped:\n%1").arg(text),
                                QMessageBox::Ok, this);
    box->setObjectName("robot_run_failed");
    box->setAttribute(Qt::WA_DeleteOnClose);
    box->open();
  });
  connect(start_, &QPushButton::clicked, this, [this] {
    NewRunDialog run_form(robotRunsFolder(), this);
    if (run_form.exec() == QDialog::Accepted) {
      startRun(run_form.configText(), run_form.configSource(), run_form.runPath());
    }
  });
  connect(resume_, &QPushButton::clicked, this, [this] {
    const QString path = QFileDialog::getOpenFileName(this, tr("Resume robot run"), robotRunsFolder(),
                                                      tr("Runs (*.db)"));
    if (!path.isEmpty())
      resumeRun(path);
  });
  connect(stop_, &QPushButton::clicked, this, [this] { worker_->requestStop(); });
  setRunning(false);
}

RobotDock::~RobotDock() {
  worker_->emergencyStop();  // never leave the robot walking unwatched
  operator_->cancel();
  thread_.quit();
  thread_.wait();
  delete operator_;
}

hw::HardwarePorts RobotDock::ports() const {
  hw::HardwarePorts p;
  p.servo = servo_->text().trimmed().toStdString();
  p.board = board_->text().trimmed().toStdString();
  p.imu = imu_->text().trimmed().toStdString();
  p.pose = pose_->text().trimmed().toStdString();
  return p;
}

void RobotDock::setPorts(const hw::HardwarePorts& p, bool lockstep) {
  servo_->setText(QString::fromStdString(p.servo));
  board_->setText(QString::fromStdString(p.board));
  imu_->setText(QString::fromStdString(p.imu));
  pose_->setText(QString::fromStdString(p.pose));
  lockstep_->setChecked(lockstep);
}

void RobotDock::showLatestReading() {
  const std::optional<RobotRunWorker::LatestReading> latest = worker_->takeLatestReading();
  if (!latest || frozen_) {
    return;
  }
  panel_->showReading(latest->reading);
  const RobotReading& r = latest->reading.reading;
  LiveReadout readout;
  readout.time_s = r.time_s;
  readout.power_w = r.power_w;
  readout.extensions = r.leg_length_mm;
  readout.walking = latest->walking;
  if (latest->step.startsWith("paused") || latest->step == "cooldown")
    readout.status = latest->step.toStdString();
  last_scene_ = hw::sceneOfReading(*latest->model, r);
  last_readout_ = readout;
  emit robotScene(*last_scene_, readout);
}

void RobotDock::redrawWithStatus(const std::string& status, bool alarm) {
  if (!last_scene_ || frozen_)
    return;
  last_readout_.status = status;
  last_readout_.alarm = alarm;
  last_readout_.walking = false;
  emit robotScene(*last_scene_, last_readout_);
}

void RobotDock::setRunning(bool running) {
  // After an emergency stop the view stays on the robot until the operator acknowledges.
  if (running_ && !running && !panel_->emergencyStopped())
    emit runFinished();
  if (running_ != running)
    emit runningChanged(running);
  running_ = running;
  // A new run waits until the operator has acknowledged an emergency stop.
  start_->setEnabled(!running && !panel_->emergencyStopped());
  resume_->setEnabled(!running && !panel_->emergencyStopped());
  stop_->setEnabled(running);
  for (QLineEdit* e : {servo_, board_, imu_, pose_})
    e->setEnabled(!running);
  lockstep_->setEnabled(!running);
  panel_->setRunning(running);
}

void RobotDock::startRun(const QString& config_text, const QString& source,
                         const QString& run_path) {
  QSettings settings;
  settings.setValue("robot/servo_port", servo_->text());
  settings.setValue("robot/board_port", board_->text());
  settings.setValue("robot/imu_port", imu_->text());
  settings.setValue("robot/pose", pose_->text());
  setRunning(true);
  panel_->setLinkStatus(tr("connecting..."), false);
  worker_->prepareRun();
  QMetaObject::invokeMethod(
      worker_,
      [worker = worker_, config_text, source, run_path, ports = ports(),
       lockstep = lockstep_->isChecked()] {
        worker->start(config_text, source, run_path, ports, lockstep);
      },
      Qt::QueuedConnection);
  emit runOpened(run_path);
}

void RobotDock::resumeRun(const QString& run_path) {
  setRunning(true);
  panel_->setLinkStatus(tr("connecting..."), false);
  worker_->prepareRun();
  QMetaObject::invokeMethod(
      worker_,
      [worker = worker_, run_path, ports = ports(), lockstep = lockstep_->isChecked()] {
        worker->resume(run_path, ports, lockstep);
      },
      Qt::QueuedConnection);
  emit runOpened(run_path);
}

}  // namespace dyret
