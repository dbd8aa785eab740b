#include "app/workbench/simulation_worker.h"

#include "engine/io/course_file.h"

namespace dyret {

SimulationWorker::SimulationWorker(const RobotModel& model, const Candidate& candidate,
                                   const SimConfig& config)
    : model_(model), candidate_(candidate), config_(config) {}

SimulationWorker::~SimulationWorker() = default;

template <typename Slot>
void SimulationWorker::guard(Slot&& slot) {
  // No exception may leave a slot (a bad morphology, a world that cannot be built): report it.
  try {
    slot();
  } catch (const std::exception& e) {
    emit failed(QString::fromStdString(e.what()));
  }
}

void SimulationWorker::start() {
  // No exception may leave a slot: report it instead.
  try {
    simulation_ = std::make_unique<Simulation>(model_, candidate_, simulatedSurface(),
                                               simulatedConfig());
  } catch (const std::exception& e) {
    emit failed(QString::fromStdString(e.what()));
    return;
  }
  timer_ = new QTimer(this);
  timer_->setTimerType(Qt::PreciseTimer);
  connect(timer_, &QTimer::timeout, this, &SimulationWorker::tick);
  timer_->start(8);
  clock_.start();
  publish();
}

void SimulationWorker::tick() {
  // With the 8 ms tick a snapshot every second tick (16 ms): 60 frames a second when idle.
  static constexpr double kFrameMs = 12.0;
  if (!simulation_) {
    return;
  }
  const double elapsed = clock_.restart() / 1000.0;
  try {
    simulation_->advance(elapsed);
  } catch (const std::exception& e) {
    emit failed(QString::fromStdString(e.what()));
  }
  last_frame_ms_ += elapsed * 1000.0;
  if (last_frame_ms_ >= kFrameMs) {
    last_frame_ms_ = 0.0;
    publish();
  }
}

void SimulationWorker::publish() {
  emit frame(simulation_->snapshot(), simulation_->readout());
}

void SimulationWorker::setGait(const GaitParams& gait) {
  guard([&] {
    if (simulation_) {
      simulation_->setGait(gait);
    }
  });
}

void SimulationWorker::setMorphology(const Morphology& morphology) {
  guard([&] {
    if (simulation_) {
      simulation_->setMorphology(morphology);
    }
  });
}

void SimulationWorker::setSurface(const Surface& surface) {
  guard([&] {
    surface_ = surface;
    const bool on_course = course_ != nullptr;
    course_.reset();
    if (simulation_) {
      if (on_course) {
        simulation_->setCourse(nullptr);
      }
      simulation_->setSurface(simulatedSurface());
      publish();
    }
  });
}

void SimulationWorker::setCourse(const QString& name_or_path) {
  guard([&] {
    course_ = std::make_shared<const Course>(resolveCourse(name_or_path.toStdString(), "course"));
    if (simulation_) {
      simulation_->setCourse(course_);
      publish();
    }
  });
}

void SimulationWorker::setVoltage(double voltage_v) {
  guard([&] {
    voltage_v_ = voltage_v;
    if (simulation_) {
      simulation_->setVoltage(voltage_v);
    }
  });
}

void SimulationWorker::setPaused(bool paused) {
  guard([&] {
    if (simulation_) {
      simulation_->setPaused(paused);
      clock_.restart();
    }
  });
}

void SimulationWorker::setSpeedFactor(double factor) {
  guard([&] {
    if (simulation_) {
      simulation_->setSpeedFactor(factor);
    }
  });
}

void SimulationWorker::setWalking(bool walking) {
  guard([&] {
    if (simulation_) {
      simulation_->setWalking(walking);
    }
  });
}

void SimulationWorker::stepOnce() {
  guard([&] {
    if (simulation_) {
      simulation_->stepTick();
      publish();
    }
  });
}

void SimulationWorker::reset() {
  guard([&] {
    if (simulation_) {
      simulation_->reset();
      publish();
    }
  });
}

void SimulationWorker::load(const GaitParams& gait, const Morphology& morphology) {
  guard([&] {
    candidate_.gait = gait;
    candidate_.morphology = morphology;
    if (!simulation_) {
      return;
    }
    restart();
  });
}

void SimulationWorker::setRobot(const Candidate& candidate, const SimConfig& config) {
  guard([&] {
    candidate_ = candidate;
    config_ = config;
    if (simulation_) {
      restart();
    }
  });
}

void SimulationWorker::setCalibration(const std::optional<Calibration>& calibration) {
  guard([&] {
    calibration_ = calibration;
    if (simulation_) {
      restart();
    }
  });
}

void SimulationWorker::setPhysics(PhysicsEngine engine) {
  guard([&] {
    config_.physics = engine;
    if (simulation_) {
      restart();
    }
  });
}

void SimulationWorker::setRotorInertia(bool on) {
  guard([&] {
    config_.servo_rotor_inertia = on;
    if (simulation_) {
      restart();
    }
  });
}

Surface SimulationWorker::simulatedSurface() const {
  Surface surface = surface_;
  if (calibration_) {
    applyCalibration(*calibration_, surface);
  }
  return surface;
}

SimConfig SimulationWorker::simulatedConfig() const {
  SimConfig config = config_;
  if (calibration_) {
    applyCalibration(*calibration_, config);
  }
  return config;
}

void SimulationWorker::restart() {
  // A fresh robot with the new legs, at once (as an evaluation would have it).
  const bool paused = simulation_->paused();
  const double speed = simulation_->speedFactor();
  simulation_ = std::make_unique<Simulation>(model_, candidate_, simulatedSurface(),
                                               simulatedConfig());
  simulation_->setVoltage(voltage_v_);
  if (course_) {
    simulation_->setCourse(course_);
  }
  simulation_->setPaused(paused);
  simulation_->setSpeedFactor(speed);
  publish();
}

}  // namespace dyret
