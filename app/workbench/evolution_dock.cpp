#include "app/workbench/evolution_dock.h"

#include <QComboBox>
#include <QDateTime>
#include <QDir>
#include <QFileDialog>
#include <QFileInfo>
#include <QHBoxLayout>
#include <QLabel>
#include <QProgressBar>
#include <QPushButton>
#include <QStandardPaths>
#include <QVBoxLayout>

#include "app/workbench/evolution_worker.h"
#include "app/workbench/metatypes.h"
#include "engine/core/error.h"
#include "engine/core/resource_paths.h"
#include "engine/store/run_report_builder.h"
#include "engine/store/run_session.h"
#include "widgets/pareto_plot.h"
#include "widgets/pareto_plot_data.h"

namespace dyret {

EvolutionDock::EvolutionDock(QWidget* parent)
    : QWidget(parent),
      preset_(new QComboBox(this)),
      start_(new QPushButton(tr("New run"), this)),
      pause_(new QPushButton(tr("Pause"), this)),
      resume_(new QPushButton(tr("Resume"), this)),
      stop_(new QPushButton(tr("Stop"), this)),
      progress_(new QProgressBar(this)),
      status_(new QLabel(tr("No run"), this)),
      plot_(new ParetoPlot(this)),
      worker_(new EvolutionWorker) {
  auto* layout = new QVBoxLayout(this);
  auto* controls = new QHBoxLayout;
  try {
    for (const auto& entry : QDir(QString::fromStdString((resourceDir() / "experiments").string()))
                                 .entryInfoList({"*.yaml"}, QDir::Files, QDir::Name)) {
      preset_->addItem(entry.baseName(), entry.absoluteFilePath());
    }
  } catch (const Error&) {
  }
  preset_->addItem(tr("Config file..."), QString());
  controls->addWidget(new QLabel(tr("Experiment"), this));
  controls->addWidget(preset_, 1);
  controls->addWidget(start_);
  controls->addWidget(pause_);
  controls->addWidget(resume_);
  controls->addWidget(stop_);
  layout->addLayout(controls);
  auto* line = new QHBoxLayout;
  line->addWidget(progress_, 1);
  line->addWidget(status_, 2);
  layout->addLayout(line);
  layout->addWidget(plot_, 1);
  setRunning(false);

  worker_->moveToThread(&thread_);
  connect(&thread_, &QThread::finished, worker_, &QObject::deleteLater);
  thread_.start();
  connect(worker_, &EvolutionWorker::progress, this,
          [this](int generation, int generations, qint64 evaluations, qint64 total, double hv) {
            if (evaluations_at_start_ < 0) {
              evaluations_at_start_ = evaluations;
              clock_.start();
            }
            progress_->setRange(0, int(total));
            progress_->setValue(int(evaluations));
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
    setRunning(false);
    if (stopped_for_good_) {
      resume_->setEnabled(false);
      stopped_for_good_ = false;
    }
    refresh();
    emit message(finished ? tr("Run finished: %1").arg(run_path_)
                          : tr("Run paused: %1").arg(run_path_));
  });
  connect(worker_, &EvolutionWorker::failed, this, [this](const QString& text) {
    setRunning(false);
    emit message(text);
  });
  connect(start_, &QPushButton::clicked, this, [this] {
    QString config = preset_->currentData().toString();
    if (config.isEmpty()) {
      config = QFileDialog::getOpenFileName(this, tr("Experiment config"), QString(),
                                            tr("Experiments (*.yaml)"));
      if (config.isEmpty()) {
        return;
      }
    }
    const QString folder =
        QStandardPaths::writableLocation(QStandardPaths::AppDataLocation) + "/runs";
    QDir().mkpath(folder);
    const QString run = folder + "/" + QFileInfo(config).baseName() + "-" +
                        QDateTime::currentDateTime().toString("yyyyMMdd-HHmmss") + ".db";
    startRun(config, run);
  });
  connect(pause_, &QPushButton::clicked, this, [this] { worker_->requestStop(); });
  // Stop: end the run here (the file stays resumable from the CLI or File > Open run).
  connect(stop_, &QPushButton::clicked, this, [this] {
    stopped_for_good_ = true;
    worker_->requestStop();
  });
  connect(resume_, &QPushButton::clicked, this, [this] {
    if (!run_path_.isEmpty()) {
      setRunning(true);
      QMetaObject::invokeMethod(worker_, "resume", Qt::QueuedConnection, Q_ARG(QString, run_path_));
    }
  });
  connect(plot_, &ParetoPlot::individualSelected, this, &EvolutionDock::selectIndividual);
  refresh_timer_.setInterval(1000);
  connect(&refresh_timer_, &QTimer::timeout, this, &EvolutionDock::refresh);
}

EvolutionDock::~EvolutionDock() {
  worker_->requestStop();
  thread_.quit();
  thread_.wait();
}

void EvolutionDock::setRunning(bool running) {
  running_ = running;
  start_->setEnabled(!running);
  pause_->setEnabled(running);
  stop_->setEnabled(running);
  resume_->setEnabled(!running && !run_path_.isEmpty());
  if (running) {
    evaluations_at_start_ = -1;
  }
}

void EvolutionDock::startRun(const QString& config_path, const QString& run_path) {
  run_path_ = run_path;
  setRunning(true);
  QMetaObject::invokeMethod(worker_, "start", Qt::QueuedConnection, Q_ARG(QString, config_path),
                            Q_ARG(QString, run_path));
  refresh_timer_.start();
  emit message(tr("Evolving into %1").arg(run_path));
}

void EvolutionDock::openRun(const QString& path) {
  run_path_ = path;
  setRunning(false);
  refresh();
  refresh_timer_.start();
}

void EvolutionDock::refresh() {
  if (run_path_.isEmpty() || !QFileInfo::exists(run_path_)) {
    return;
  }
  // Read-only, beside whoever writes (WAL): a short read on the GUI thread.
  try {
    const auto store = RunStore::open(run_path_.toStdString(), true);
    const RunReport report = buildRunReport(*store);
    plot_->showData(plotDataFromReport(report));
    if (!running_) {
      status_->setText(tr("%1: %2 evaluations, %3/%4 generations, hypervolume %5")
                           .arg(QFileInfo(run_path_).fileName())
                           .arg(report.evaluations.size())
                           .arg(report.generations.size())
                           .arg(report.generations_planned)
                           .arg(report.final_hypervolume, 0, 'f', 4));
    }
  } catch (const Error& e) {
    status_->setText(QString::fromStdString(e.what()));
  }
}

void EvolutionDock::selectIndividual(qint64 id) {
  try {
    const auto store = RunStore::open(run_path_.toStdString(), true);
    const ExperimentConfig config = runConfig(*store);
    const auto individual = store->individual(id);
    if (config.isTestProblem() || !individual) {
      emit message(tr("Individual %1 has no gait to show").arg(id));
      return;
    }
    const Candidate candidate = config.genome.decode(individual->genes);
    emit candidateSelected(candidate.gait, candidate.morphology,
                           tr("individual %1 of %2").arg(id).arg(QFileInfo(run_path_).fileName()));
  } catch (const Error& e) {
    emit message(QString::fromStdString(e.what()));
  }
}

}  // namespace dyret
