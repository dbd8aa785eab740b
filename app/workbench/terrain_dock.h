#pragma once

#include <QString>
#include <QThread>
#include <QWidget>
#include <optional>
#include <vector>

#include "engine/adaptation/adaptation_loop.h"
#include "engine/gait/gait_params.h"
#include "engine/model/morphology.h"
#include "engine/store/baseline_store.h"
#include "engine/terrain/cot_map_model.h"

class QComboBox;
class QLabel;
class QLineEdit;
class QProgressBar;
class QPushButton;
class QSpinBox;
class QTableWidget;

namespace dyret {

class CotHeatMap;
class TerrainFeaturesPlot;
class TerrainWorker;

/// Morphology adaptation to terrain (P6) in the workbench: walk or open a baseline, see its
/// cost-of-transport map as a heat map over the 5 × 5 leg-length grid with its uncertainty,
/// adapt on a course in simulation and watch the walks arrive: the cell the legs are on, the
/// path they took, the terrain sensed over time. Selecting a walk shows the map as the robot
/// queried it then; clicking a cell plays that morphology's gait in the editor.
class TerrainDock : public QWidget {
  Q_OBJECT

 public:
  explicit TerrainDock(QWidget* parent = nullptr);
  ~TerrainDock() override;

  /// Reads a baseline file and shows its map (false and a message when it cannot).
  bool openBaseline(const QString& path);
  /// Starts an adaptation run on a course (bundled name or file) from the open baseline.
  void startAdaptation(const QString& course, AdaptationPolicy policy, qint64 seed);
  void stop();
  bool running() const { return running_; }

  QString baselinePath() const { return baseline_path_; }
  const std::vector<AdaptationIteration>& iterations() const { return iterations_; }
  CotHeatMap* heatMap() const { return heat_map_; }
  TerrainFeaturesPlot* featuresPlot() const { return features_; }
  QTableWidget* walkTable() const { return table_; }
  /// Shows the map as it was queried after walk `index`.
  void showWalk(int index);

 signals:
  /// A cell clicked: its gait (the conservative individual for its legs) and its legs.
  void candidateRequested(const dyret::GaitParams& gait, const dyret::Morphology& morphology,
                          const QString& label);
  void message(const QString& text);
  void runningChanged(bool running);
  void adaptationFinished(const QString& summary);

 private:
  void setRunning(bool running);
  void addIteration(const AdaptationIteration& iteration);
  /// The map at the mean features of one of the baseline's surfaces.
  void showSurfaceMeans(int index);

  QLineEdit* surfaces_{nullptr};
  QSpinBox* seeds_{nullptr};
  QPushButton* walk_baseline_{nullptr};
  QLabel* baseline_label_{nullptr};
  QComboBox* course_{nullptr};
  QComboBox* policy_{nullptr};
  QSpinBox* seed_{nullptr};
  QPushButton* adapt_{nullptr};
  QPushButton* stop_{nullptr};
  QComboBox* map_at_{nullptr};
  QProgressBar* progress_{nullptr};
  QLabel* status_{nullptr};
  CotHeatMap* heat_map_{nullptr};
  TerrainFeaturesPlot* features_{nullptr};
  QTableWidget* table_{nullptr};

  QString baseline_path_;
  std::vector<BaselineWalk> baseline_walks_;
  std::optional<BaselinePlan> baseline_plan_;  ///< the open baseline's robot, protocol, gait
  CotMapModel baseline_map_;
  struct SurfaceMeans {
    std::string surface;
    double roughness{0.0}, hardness{0.0};
  };
  std::vector<SurfaceMeans> surface_means_;
  std::vector<AdaptationIteration> iterations_;
  AdaptationPolicy running_policy_{AdaptationPolicy::kAdaptive};
  std::optional<GridCell> start_cell_;
  bool running_{false};
  QThread thread_;
  TerrainWorker* worker_{nullptr};
};

}  // namespace dyret
