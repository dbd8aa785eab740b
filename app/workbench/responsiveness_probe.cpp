#include "app/workbench/responsiveness_probe.h"

#include <algorithm>

#include "widgets/robot_view.h"

namespace dyret {

ResponsivenessProbe::ResponsivenessProbe(const RobotView* view, QObject* parent)
    : QObject(parent), view_(view) {
  timer_.setInterval(5);
  timer_.setTimerType(Qt::PreciseTimer);
  connect(&timer_, &QTimer::timeout, this, &ResponsivenessProbe::tick);
}

void ResponsivenessProbe::start() {
  clock_.start();
  second_.start();
  last_ms_ = 0;
  frames_at_second_ = view_->framesDrawn();
  timer_.start();
}

void ResponsivenessProbe::tick() {
  const qint64 now = clock_.elapsed();
  const double gap = double(now - last_ms_) - timer_.interval();
  last_ms_ = now;
  gaps_.push_back(std::max(gap, 0.0));
  max_stall_ms_ = std::max(max_stall_ms_, gap);
  if (second_.elapsed() >= 1000) {
    const long frames = view_->framesDrawn();
    fps_.push_back(1000.0 * double(frames - frames_at_second_) / double(second_.restart()));
    frames_at_second_ = frames;
  }
}

double ResponsivenessProbe::medianStallMs() const {
  std::vector<double> sorted = gaps_;
  if (sorted.empty()) {
    return 0.0;
  }
  std::sort(sorted.begin(), sorted.end());
  return sorted[sorted.size() / 2];
}

}  // namespace dyret
