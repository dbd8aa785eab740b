#pragma once

#include <QElapsedTimer>
#include <QObject>
#include <QTimer>
#include <vector>

namespace dyret {

class RobotView;

/// Measures how the UI thread keeps up: a 5 ms timer records the longest gap between its ticks
/// (a stall of the event loop) and the 3D view's frames per second.
class ResponsivenessProbe : public QObject {
  Q_OBJECT

 public:
  explicit ResponsivenessProbe(const RobotView* view, QObject* parent = nullptr);
  void start();
  /// Longest gap beyond the timer's period (ms), and the median and minimum of the per-second
  /// frame rates seen so far.
  double maxStallMs() const { return max_stall_ms_; }
  std::vector<double> framesPerSecond() const { return fps_; }
  double medianStallMs() const;

 private:
  void tick();

  const RobotView* view_;
  QTimer timer_;
  QElapsedTimer clock_;
  QElapsedTimer second_;
  qint64 last_ms_{0};
  long frames_at_second_{0};
  double max_stall_ms_{0.0};
  std::vector<double> gaps_;
  std::vector<double> fps_;
};

}  // namespace dyret
