#include "app/workbench/robot_run_worker.h"

#include "app/workbench/panel_operator.h"
#include "engine/core/error.h"
#include "engine/robot_run/hardware_backend.h"
#include "engine/io/experiment_config.h"

namespace dyret {

namespace {

/// Lends the panel's operator to a backend that wants to own one.
class BorrowedOperator : public hw::Operator {
 public:
  explicit BorrowedOperator(hw::Operator& op) : op_(op) {}
  void show(const std::string& s, const std::string& i) override { op_.show(s, i); }
  bool ready(const std::string& w) override { return op_.ready(w); }
  hw::FallChoice afterFall(const std::string& w, int n) override { return op_.afterFall(w, n); }
  hw::ProblemChoice afterProblem(const std::string& w) override { return op_.afterProblem(w); }
  std::optional<double> measuredDistanceM(const std::string& w) override {
    return op_.measuredDistanceM(w);
  }

 private:
  hw::Operator& op_;
};

}  // namespace

BackendFactory RobotRunWorker::factory(const hw::HardwarePorts& ports, bool lockstep) {
  return [this, ports, lockstep](const ExperimentConfig& config,
                                 const RobotModel& model) -> std::unique_ptr<EvaluationBackend> {
    hw::HardwareOptions options;
    options.lockstep = lockstep;
    auto backend = hw::SupervisedRobotBackend::connect(
        config, model, ports, options, std::make_unique<BorrowedOperator>(operator_),
        &emergency_stop_);
    backend_ = backend.get();
    return backend;
  };
}

void RobotRunWorker::start(const QString& config_text, const QString& source,
                           const QString& run_path, const hw::HardwarePorts& ports, bool lockstep) {
  run(run_path, [&] {
    const std::string text = config_text.toStdString();
    ExperimentConfig config = parseExperimentConfig(text, source.toStdString());
    config.threads = 1;  // one robot
    return startRun(run_path.toStdString(), config, text, false, factory(ports, lockstep));
  });
}

void RobotRunWorker::resume(const QString& run_path, const hw::HardwarePorts& ports,
                            bool lockstep) {
  run(run_path, [&] { return resumeRun(run_path.toStdString(), 1, factory(ports, lockstep)); });
}

void RobotRunWorker::addNote(const QString& text) {
  std::lock_guard<std::mutex> lock(notes_mutex_);
  notes_.push_back(text.toStdString());
}

std::optional<RobotRunWorker::LatestReading> RobotRunWorker::takeLatestReading() {
  std::lock_guard<std::mutex> lock(latest_mutex_);
  std::optional<LatestReading> latest = std::move(latest_);
  latest_.reset();
  return latest;
}

void RobotRunWorker::run(const QString& run_path,
                         const std::function<std::unique_ptr<RunSession>()>& open) {
  operator_fall_ = false;
  operator_.reset();
  backend_ = nullptr;
  // No exception may leave a slot.
  try {
    const std::unique_ptr<RunSession> session = open();
    RunStore& store = *session->store;
    const auto tell = [this](EventKind kind, std::int64_t individual, const std::string& text) {
      QString what = QString::fromStdString(text);
      if (individual > 0)
        what = tr("individual %1: %2").arg(individual).arg(what);
      emit eventRecorded(QDateTime::currentDateTime(),
                         QString::fromUtf8(eventKindName(kind).data(),
                                           int(eventKindName(kind).size())),
                         what);
    };
    backend_->attachToRun(store, session->resumed_in_flight, tell);
    hw::Supervisor& supervisor = backend_->supervisor();
    supervisor.setFallSignal(&operator_fall_);
    const int population = session->config.resolvedPopulation();
    const int total = population * session->config.generations;
    int done = int(session->run->toldEvaluations());
    const auto started = std::chrono::steady_clock::now();
    const int done_at_start = done;
    const auto model = std::make_shared<const RobotModel>(*session->model);
    // The control loop only leaves its newest reading here; the GUI draws it on its own timer.
    supervisor.setObserver([&](const RobotReading& r, const Morphology& commanded) {
      {
        std::lock_guard<std::mutex> lock(notes_mutex_);
        for (const std::string& note : notes_) {
          store.recordEvent(EventKind::kNote, supervisor.currentIndividual(), note);
          tell(EventKind::kNote, supervisor.currentIndividual(), note);
        }
        notes_.clear();
      }
      SupervisedReading s{r, commanded, done, total, population, 0.0};
      const double elapsed =
          std::chrono::duration<double>(std::chrono::steady_clock::now() - started).count();
      s.seconds_per_evaluation = done > done_at_start ? elapsed / (done - done_at_start) : 0.0;
      std::lock_guard<std::mutex> lock(latest_mutex_);
      latest_ = LatestReading{std::move(s), supervisor.step() == hw::SupervisorStep::kWalk,
                              QString::fromUtf8(hw::stepName(supervisor.step()).data(),
                                                int(hw::stepName(supervisor.step()).size())),
                              model};
    });
    const RunEnding ending = runToTheEnd(
        *session, &stop_,
        [&](const RunProgress& p) {
          done = int(p.evaluations);
          emit progress(done, total);
        },
        "stopped from the workbench");
    emit stopped(run_path, ending.finished, QString::fromStdString(ending.why));
  } catch (const std::exception& e) {
    emit failed(QString::fromStdString(e.what()));
  }
}

}  // namespace dyret
