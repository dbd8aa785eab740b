#pragma once

#include <QWidget>
#include <optional>
#include <vector>

namespace dyret {

/// One measured walk's sensed terrain, at the time it started.
struct SensedFeatures {
  double time_s{0.0};
  double roughness_mse_mm2{0.0};
  double hardness{0.0};  ///< 0: not sensed
};

/// The terrain the robot sensed over time: roughness (depth-camera plane-fit MSE, mm², left
/// axis) and hardness (the front feet's force peaks, N, right axis) per measured walk, one walk
/// marked.
class TerrainFeaturesPlot : public QWidget {
  Q_OBJECT

 public:
  explicit TerrainFeaturesPlot(QWidget* parent = nullptr);
  ~TerrainFeaturesPlot() override;
  void setFeatures(const std::vector<SensedFeatures>& features,
                   std::optional<std::size_t> marked = std::nullopt);
  std::size_t points() const;
  QSize sizeHint() const override { return {420, 260}; }

 private:
  struct Impl;
  Impl* impl_;
};

}  // namespace dyret
