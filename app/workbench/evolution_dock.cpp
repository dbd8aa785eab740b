#include "app/workbench/evolution_dock.h"

#include <QFileInfo>
#include <QHBoxLayout>
#include <QLabel>
#include <QProgressBar>
#include <QPushButton>
#include <QStandardPaths>
#include <QVBoxLayout>

#include "app/workbench/evolution_worker.h"
#include "app/workbench/metatypes.h"
#include "app/workbench/new_run_dialog.h"
#include "app/workbench/run_reader.h"
#include "app/workbench/transfer_worker.h"
#include "engine/core/build_info.h"
#include "engine/core/error.h"
#include "engine/core/text_file.h"
#include "engine/sim/physics_engine.h"
#include "engine/store/individual_export.h"
#include "engine/store/run_session.h"
#include "widgets/pareto_plot.h"

namespace dyret {

namespace {

/// Check transfer flags a gait whose speeds in the two engines are further apart than this (as
/// `dyret-cli transfer`'s default).
constexpr double kTransferTolerance = 0.1;

}  // namespace

EvolutionDock::EvolutionDock(QWidget* parent)
    : QWidget(parent),
      start_(new QPushButton(tr("New run..."), this)),
      pause_(new QPushButton(tr("Pause"), this)),
      resume_(new QPushButton(tr("Resume"), this)),
      stop_(new QPushButton(tr("Stop"), this)),
      check_(new QPushButton(tr("Check transfer"), this)),
      progress_(new QProgressBar(this)),
      status_(new QLabel(tr("No run"), this)),
      plot_(new ParetoPlot(this)),
      worker_(new EvolutionWorker),
      reader_(new RunReader),
      transfer_(new TransferWorker) {
  start_->setObjectName("new_run");
  check_->setObjectName("check_transfer");
  resume_->setObjectName("resume_run");
  registerWorkbenchMetaTypes();
  auto* layout = new QVBoxLayout(this);
  auto* controls = new QHBoxLayout;
  start_->setToolTip(tr("A preset or a config file, with its common fields in a form"));
  controls->addWidget(start_);
  controls->addWidget(pause_);
  controls->addWidget(resume_);
  controls->addWidget(stop_);
  controls->addWidget(check_);
  // One row for the run's controls and progress: the plots get the height.
  controls->addWidget(progress_, 1);
  layout->addLayout(controls);
  status_->setWordWrap(false);
  status_->setSizePolicy(QSizePolicy::Ignored, QSizePolicy::Preferred);
  layout->addWidget(status_);
  layout->addWidget(plot_, 1);
  layout->setContentsMargins(4, 4, 4, 4);
  setRunning(false);

  worker_->moveToThread(&thread_);
  connect(&thread_, &QThread::finished, worker_, &QObject::deleteLater);
  thread_.start();
  reader_->moveToThread(&reader_thread_);
  connect(&reader_thread_, &QThread::finished, reader_, &QObject::deleteLater);
  reader_thread_.start();
  transfer_->moveToThread(&transfer_thread_);
  connect(&transfer_thread_, &QThread::finished, transfer_, &QObject::deleteLater);
  transfer_thread_.start();
  connect(reader_, &RunReader::loaded, this, &EvolutionDock::showLoaded);
  connect(reader_, &RunReader::failed, this, [this](const QString& path, const QString& text) {
    if (path == run_path_) {
      status_->setText(text);
    }
  });
  connect(worker_, &EvolutionWorker::progress, this,
          [this](int generation, int generations, qint64 evaluations, qint64 total, double hv) {
            if (evaluations_at_start_ < 0) {
              evaluations_at_start_ = evaluations;
              clock_.start();
            }
            progress_->setRange(0, int(total));
            progress_->setValue(int(evaluations));
            progress_->setFormat(tr("%p%"));
            const double seconds = clock_.elapsed() / 1000.0;
            const double rate = seconds > 0 ? (evaluations - evaluations_at_start_) / seconds : 0.0;
            const double eta = rate > 0 ? (total - evaluations) / rate : 0.0;
            status_->setText(tr("generation %1/%2, %3 evaluations/s, ETA %4:%5, hypervolume %6")
                                 .arg(std::min(generation + 1, generations))
                                 .arg(generations)
                                 .arg(rate, 0, 'f', 1)
                                 .arg(int(eta) / 60)
                                 .arg(int(eta) % 60, 2, 10, QChar('0'))
                                 .arg(hv, 0, 'f', 4));
          });
  connect(worker_, &EvolutionWorker::stopped, this, [this](const QString&, bool finished) {
    if (stopped_for_good_) {
      ended_here_ = true;
      stopped_for_good_ = false;
    }
    setRunning(false);
    refresh();
    emit message(finished ? tr("Run finished: %1").arg(run_path_)
                          : tr("Run paused: %1").arg(run_path_));
  });
  connect(worker_, &EvolutionWorker::failed, this, [this](const QString& text) {
    setRunning(false);
    emit message(text);
  });
  connect(start_, &QPushButton::clicked, this, &EvolutionDock::showNewRunForm);
  connect(pause_, &QPushButton::clicked, this, [this] { worker_->requestStop(); });
  // Stop: end the run here (the file stays resumable from the CLI or File > Open run).
  connect(stop_, &QPushButton::clicked, this, [this] {
    stopped_for_good_ = true;
    worker_->requestStop();
  });
  connect(resume_, &QPushButton::clicked, this, [this] {
    if (!run_path_.isEmpty()) {
      setRunning(true);
      worker_->prepareRun();
      QMetaObject::invokeMethod(
          worker_, [worker = worker_, path = run_path_] { worker->resume(path); },
          Qt::QueuedConnection);
    }
  });
  connect(plot_, &ParetoPlot::individualSelected, this, &EvolutionDock::selectIndividual);
  connect(check_, &QPushButton::clicked, this, [this] {
    if (checking_)
      transfer_->requestStop();
    else
      checkTransfer();
  });
  connect(transfer_, &TransferWorker::progress, this,
          [this](int done, int total, qint64 individual, double disagreement) {
            progress_->setRange(0, total);
            progress_->setValue(done);
            progress_->setFormat(tr("transfer %v/%m"));
            status_->setText(tr("Transfer check: individual %1 walks %2 % apart in the engines")
                                 .arg(individual)
                                 .arg(100.0 * disagreement, 0, 'f', 1));
            refresh();  // its colour on the plot at once
          });
  connect(transfer_, &TransferWorker::finished, this,
          [this](const QString& path, int checked, int flagged, bool stopped) {
            setChecking(false);
            plot_->setPointColour(ParetoPlot::PointColour::kEngineDisagreement);
            refresh();
            emit message(tr("%1: %2 of %3 front gaits flagged, their speeds more than %4 % apart "
                            "in the two engines%5")
                             .arg(QFileInfo(path).fileName())
                             .arg(flagged)
                             .arg(checked)
                             .arg(100 * kTransferTolerance)
                             .arg(stopped ? tr(" (stopped: the rest not walked)") : QString()));
          });
  connect(transfer_, &TransferWorker::failed, this, [this](const QString& text) {
    setChecking(false);
    emit message(text);
  });
  refresh_timer_.setInterval(1000);
  connect(&refresh_timer_, &QTimer::timeout, this, &EvolutionDock::refresh);
}

EvolutionDock::~EvolutionDock() {
  worker_->requestStop();
  transfer_->requestStop();
  thread_.quit();
  reader_thread_.quit();
  transfer_thread_.quit();
  thread_.wait();
  reader_thread_.wait();
  transfer_thread_.wait();
}

void EvolutionDock::showNewRunForm() {
  const QString folder =
      QStandardPaths::writableLocation(QStandardPaths::AppDataLocation) + "/runs";
  NewRunDialog form(folder, this);
  if (form.exec() == QDialog::Accepted) {
    startRunFromText(form.configText(), form.configSource(), form.runPath());
  }
}

void EvolutionDock::setRobotRunActive(bool active) {
  robot_run_active_ = active;
  start_->setEnabled(!running_ && !checking_ && !active);
  start_->setToolTip(active ? tr("A robot run is writing its run file") : QString());
  resume_->setEnabled(resumable());
}

void EvolutionDock::setRunning(bool running) {
  running_ = running;
  start_->setEnabled(!running && !checking_ && !robot_run_active_);
  pause_->setEnabled(running);
  stop_->setEnabled(running);
  resume_->setEnabled(resumable());
  setChecking(checking_);
  if (running) {
    evaluations_at_start_ = -1;
  }
}

void EvolutionDock::setChecking(bool checking) {
  checking_ = checking;
  start_->setEnabled(!running_ && !checking && !robot_run_active_);
  resume_->setEnabled(resumable());
  check_->setText(checking ? tr("Stop check") : tr("Check transfer"));
  const bool can_walk = physicsEngineBuilt(PhysicsEngine::kMujoco);
  check_->setEnabled(checking || (!running_ && !run_path_.isEmpty() && shown_walks_ && can_walk));
  check_->setToolTip(
      !can_walk ? tr("This build has no MuJoCo: the check walks each gait in both engines")
                : tr("Walk the front in both physics engines with the same seeds (3 walks each) "
                     "and colour the plot by how far apart they walked; the walks are kept in "
                     "the run file"));
}

void EvolutionDock::checkTransfer(int times) {
  if (checking_ || running_ || run_path_.isEmpty())
    return;
  setChecking(true);
  transfer_->prepareCheck();
  QMetaObject::invokeMethod(
      transfer_, [worker = transfer_, path = run_path_, times] {
        worker->check(path, times, kTransferTolerance);
      },
      Qt::QueuedConnection);
  emit message(tr("Checking transfer: %1's front in both physics engines").arg(run_path_));
}

void EvolutionDock::startRun(const QString& config_path, const QString& run_path) {
  try {
    const auto text = readWholeFile(config_path.toStdString());
    if (!text) {
      emit message(tr("%1: no such file or not readable").arg(config_path));
      return;
    }
    startRunFromText(QString::fromStdString(*text), config_path, run_path);
  } catch (const Error& e) {
    emit message(QString::fromStdString(e.what()));
  }
}

void EvolutionDock::startRunFromText(const QString& config_text, const QString& source,
                                     const QString& run_path) {
  run_path_ = run_path;
  shown_evaluations_ = -1;
  shown_finished_ = false;
  shown_writer_.clear();
  shown_walks_ = false;
  ended_here_ = false;
  setRunning(true);
  worker_->prepareRun();
  QMetaObject::invokeMethod(
      worker_,
      [worker = worker_, config_text, source, run_path, calibration = calibration_] {
        worker->start(config_text, source, run_path, calibration);
      },
      Qt::QueuedConnection);
  refresh_timer_.start();
  emit runStarted(run_path);
  emit message(tr("Evolving into %1").arg(run_path));
}

bool EvolutionDock::resumable() const {
  // Not a finished run, and not one another process writes (that one is shown read-only).
  return !running_ && !checking_ && !robot_run_active_ && !ended_here_ && !run_path_.isEmpty() &&
         !shown_finished_ && shown_writer_.isEmpty();
}

void EvolutionDock::openRun(const QString& path) {
  run_path_ = path;
  shown_evaluations_ = -1;
  shown_finished_ = false;
  shown_writer_.clear();
  shown_walks_ = false;
  ended_here_ = false;
  setRunning(false);
  refresh();
  refresh_timer_.start();
}

void EvolutionDock::refresh() {
  if (run_path_.isEmpty() || !QFileInfo::exists(run_path_)) {
    return;
  }
  // A read already in flight may predate the latest writes: read once more after it.
  if (!reader_->request(run_path_)) {
    refresh_again_ = true;
  }
}

void EvolutionDock::showLoaded(const QString& path, const PlotData& plot_data,
                               const RunFileSummary& summary) {
  if (path != run_path_) {
    return;  // a read of the run shown before
  }
  // Redrawing the plots is the costly part on this thread: only when the file changed.
  if (summary.evaluations != shown_evaluations_ || summary.generations_done != shown_generations_ ||
      plot_data.disagreement != shown_disagreement_) {
    plot_->showData(plot_data);
    shown_evaluations_ = summary.evaluations;
    shown_generations_ = summary.generations_done;
    shown_disagreement_ = plot_data.disagreement;
  }
  shown_finished_ = summary.finished;
  shown_writer_ = summary.writer;
  shown_walks_ = summary.walks;
  resume_->setEnabled(resumable());
  setChecking(checking_);
  if (!running_ && !checking_) {
    // A run read from its file: the bar shows its generations, full when it is finished.
    progress_->setRange(0, std::max(1, summary.generations_planned));
    progress_->setValue(summary.finished ? progress_->maximum()
                                         : std::min(summary.generations_done,
                                                    std::max(1, summary.generations_planned)));
    progress_->setFormat(summary.finished ? tr("finished") : tr("%v/%m generations"));
    QString text = tr("%1: %2 evaluations, %3/%4 generations, hypervolume %5")
                       .arg(summary.file_name)
                       .arg(summary.evaluations)
                       .arg(summary.generations_done)
                       .arg(summary.generations_planned)
                       .arg(summary.final_hypervolume, 0, 'f', 4);
    if (!summary.writer.isEmpty()) {
      text += tr(" - read-only: being written by %1").arg(summary.writer);
    } else if (summary.finished) {
      text += tr(" - finished");
    }
    status_->setText(text);
    status_->setToolTip(summary.writer_detail);
  }
  if (refresh_again_) {
    refresh_again_ = false;
    refresh();
  }
}

void EvolutionDock::selectIndividual(qint64 id) {
  try {
    const auto store = RunStore::open(run_path_.toStdString(), RunAccess::kRead);
    const ExperimentConfig config = runConfig(*store);
    const auto individual = store->individual(id);
    if (config.isTestProblem() || !individual) {
      emit message(tr("Individual %1 has no gait to show").arg(id));
      return;
    }
    // The gait file an export of it writes, with the run's provenance (as `dyret-cli export`).
    selected_file_ = exportIndividual(*store, run_path_.toStdString(), id,
                                      "dyret-workbench " + programVersion());
    emit candidateSelected(selected_file_->gait, selected_file_->morphology,
                           tr("individual %1 of %2").arg(id).arg(QFileInfo(run_path_).fileName()));
  } catch (const Error& e) {
    emit message(QString::fromStdString(e.what()));
  }
}

}  // namespace dyret
