// engine/terrain: the cost-of-transport map of the thesis' P6 (`dyret-facts.md` §8.3): for
// each of the 25 morphologies of the 5 × 5 leg-length grid, cost of transport as a degree-2
// polynomial of the sensed terrain (roughness, hardness), fitted by least squares, with how
// uncertain the fit is; refitted cell by cell as walks come in.
#pragma once

#include <array>
#include <string>
#include <vector>

namespace dyret {

/// A cell of the 5 × 5 morphology grid: femur extension index × 12.5 mm, tibia × 20 mm.
struct GridCell {
  int femur{0};  ///< 0..4
  int tibia{0};  ///< 0..4
  bool operator==(const GridCell&) const = default;
  /// The robot's map index: femur + 5 · tibia.
  int index() const { return femur + 5 * tibia; }
  static GridCell ofIndex(int index) { return {index % 5, index / 5}; }
  double femurExtensionMm() const { return 12.5 * femur; }
  double tibiaExtensionMm() const { return 20.0 * tibia; }
};

/// One walk: the terrain features sensed during it and the cost of transport measured.
struct CotSample {
  double roughness{0.0};  ///< point-cloud MSE, mm²
  double hardness{0.0};   ///< front legs' force peak; 0: not sensed
  double cot{0.0};
};

/// A cell's prediction for some features.
struct CotPrediction {
  double cot{0.0};
  /// Standard deviation of the predicted mean (from the parameters' covariance), and of one
  /// new walk there (the residual variance added). Infinite while too few walks fix them.
  double sd_mean{0.0};
  double sd_walk{0.0};
  int samples{0};              ///< walks the fit used
  bool roughness_only{false};  ///< the 1-D model answered (no hardness asked or fitted)
  bool extrapolated{false};    ///< the features lie outside those the fit has seen
  bool known() const { return samples > 0; }
};

/// One cell's polynomial: cot ~ 1, r, h, r², r·h, h² (the 2-D model) and cot ~ 1, r, r² (the
/// roughness-only model, its roughness clamped to the range fitted, as the robot's is). The
/// roughness-only model also answers while the 2-D fit has no more walks than coefficients (6).
class CellCotModel {
 public:
  void add(const CotSample& sample);
  const std::vector<CotSample>& samples() const { return samples_; }
  /// For hardness 0 (not sensed) the roughness-only model answers.
  CotPrediction predict(double roughness, double hardness) const;

 private:
  struct Fit {
    std::vector<double> coefficients;  ///< on standardised features
    std::vector<double> covariance;    ///< row-major, of the coefficients
    double residual_variance{0.0};
    bool determined{false};  ///< more walks than coefficients: the uncertainty is finite
  };
  void refit();
  Fit fit2d_;
  Fit fit1d_;
  std::vector<CotSample> samples_;
  // Standardisation of the features (fitted ranges too).
  double r_mean_{0.0}, r_scale_{1.0}, h_mean_{0.0}, h_scale_{1.0};
  double r_min_{0.0}, r_max_{0.0}, h_min_{0.0}, h_max_{0.0};
  int with_hardness_{0};
};

/// The 25 cells' models.
class CotMapModel {
 public:
  void add(GridCell cell, const CotSample& sample);
  const CellCotModel& cell(GridCell c) const { return cells_[static_cast<std::size_t>(c.index())]; }
  /// The map for these features: 25 predictions, index = femur + 5 · tibia.
  std::array<CotPrediction, 25> predict(double roughness, double hardness) const;

 private:
  std::array<CellCotModel, 25> cells_;
};

}  // namespace dyret
