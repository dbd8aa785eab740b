#pragma once

#include <QMainWindow>
#include <QString>
#include <QThread>
#include <memory>
#include <optional>

#include "engine/eval/calibration.h"
#include "engine/eval/robot_revision.h"
#include "engine/io/gait_file.h"

#include "engine/gait/gait_params.h"
#include "engine/model/morphology.h"

class QAction;
class QComboBox;
class QDockWidget;
class QDoubleSpinBox;
class QUndoStack;
class QMenu;

namespace dyret {
class RobotModel;
class RobotSummaryWidget;
class RobotView;
class GaitPanel;
class MorphologyPanel;
class FeasibilityPanel;
class SplineEditor;
class EvolutionDock;
class CampaignDock;
class TerrainDock;
class RobotDock;
class SimulationWorker;
struct GaitFile;

/// The workbench window: wiring only; behaviour lives in the engine and the widgets. The live
/// simulation runs in a SimulationWorker on its own thread.
class MainWindow : public QMainWindow {
  Q_OBJECT

 public:
  /// Opens the robot at `urdf_path` as the revision `robot` (its servos, leg ranges and
  /// controller rules); shows the reason in the window when it cannot be loaded.
  explicit MainWindow(const QString& urdf_path, const RobotRevision& robot = RobotRevision{},
                      QWidget* parent = nullptr);
  ~MainWindow() override;

  const RobotModel* robot() const { return robot_.get(); }
  RobotSummaryWidget* robotSummary() const { return summary_; }
  RobotView* robotView() const { return view_; }
  GaitPanel* gaitPanel() const { return gait_panel_; }
  MorphologyPanel* morphologyPanel() const { return morphology_panel_; }
  SplineEditor* splineEditor() const { return spline_; }
  QUndoStack* undoStack() const { return undo_; }
  EvolutionDock* evolutionDock() const { return evolution_; }
  CampaignDock* campaignDock() const { return campaign_; }
  RobotDock* robotDock() const { return robot_supervisor_; }
  TerrainDock* terrainDock() const { return terrain_; }
  /// Shows a run file in the evolution dock (and keeps refreshing it).
  void openRun(const QString& path);
  /// Shows a campaign folder (made by `dyret-cli campaign`) in the campaign dock; double-clicking
  /// one of its runs opens that run in the evolution dock.
  void openCampaign(const QString& dir);
  /// Opens a P6 baseline file in the terrain dock (false and a status message when bad).
  bool openBaseline(const QString& path);
  /// Adapts the legs on a course in the terrain dock, from the open baseline.
  void startAdaptation(const QString& course);
  /// Walks a terrain course (a bundled name or a file) in the live simulation.
  /// The live robot walks in this engine (the toolbar's Physics).
  void setPhysics(PhysicsEngine engine);
  void walkCourse(const QString& course);
  /// Brings the terrain dock to the front.
  void showTerrainDock();
  /// Writes what the editor shows as a gait file (by the extension: .yaml, .json, .ros.yaml):
  /// an unedited individual of a run with its provenance, as `dyret-cli export` writes it.
  bool exportGait(const QString& path);
  /// Puts a run file first in File > Recent runs.
  void rememberRun(const QString& path);

  /// Loads a gait file into the editor and the live simulation. @return false (and says why in
  /// the status bar) when the file is bad.
  bool openGaitFile(const QString& path);
  /// Gait and morphology into the editor and the 3D view (a clicked individual, a file).
  void loadCandidate(const GaitParams& gait, const Morphology& morphology);

  /// Simulates and checks against another robot revision (the toolbar's Robot choice; a gait
  /// file or a run that names its robot).
  void setRobotRevision(const RobotRevision& revision);
  const RobotRevision& robotRevision() const { return revision_; }
  /// Fitted simulation parameters (`--calibration`): the live simulation uses them while the
  /// robot is the one they were fitted on; runs started here keep them (none: uncalibrated).
  void setCalibration(const std::optional<Calibration>& calibration, const QString& source = {});
  const std::optional<Calibration>& calibration() const { return calibration_; }
  /// Every dock docked and shown where it was first built (View > Reset layout).
  void resetLayout();
  /// Help > Keyboard shortcuts (F1): every key of the window.
  void showShortcuts();
  static QString shortcutsText();

 protected:
  void closeEvent(QCloseEvent* event) override;

 private:
  /// Hands the calibration to the live simulation (if it fits the robot) and the evolution.
  void pushCalibration();
  void buildToolBar();
  void buildDocks();
  void startSimulation();
  void editorChanged();
  /// Shows a gait in the panel and the spline editor (undo, redo, loading).
  void showGait(const GaitParams& gait);
  void updateRecentRuns();
  void saveGait();
  bool showsLoadedFileUnedited() const;
  void updateTitle();

  std::unique_ptr<RobotModel> robot_;
  RobotSummaryWidget* summary_;
  RobotView* view_{nullptr};
  GaitPanel* gait_panel_{nullptr};
  MorphologyPanel* morphology_panel_{nullptr};
  FeasibilityPanel* feasibility_{nullptr};
  SplineEditor* spline_{nullptr};
  EvolutionDock* evolution_{nullptr};
  CampaignDock* campaign_{nullptr};
  QDockWidget* campaign_dock_{nullptr};
  TerrainDock* terrain_{nullptr};
  QDockWidget* terrain_dock_{nullptr};
  QDockWidget* evolution_dock_{nullptr};
  RobotDock* robot_supervisor_{nullptr};
  bool showing_robot_{false};
  QMenu* recent_menu_{nullptr};
  QUndoStack* undo_{nullptr};
  GaitParams shown_gait_{HighLevelGait{}};
  Morphology shown_morphology_;  ///< what the editor shows (the undo stack's "before")
  QMenu* view_menu_{nullptr};
  RobotRevision revision_;
  std::optional<Calibration> calibration_;
  QString calibration_source_;
  QComboBox* robot_choice_{nullptr};
  std::optional<GaitFile> loaded_file_;  ///< the file or individual last loaded into the editor
  QByteArray default_layout_;
  QAction* play_{nullptr};
  QComboBox* surface_{nullptr};
  QComboBox* physics_{nullptr};  ///< the engine the live robot walks in
  QAction* rotors_{nullptr};     ///< the servos' rotor inertia in the live robot's joints
  PhysicsEngine livePhysics() const;
  /// The live simulation's config for the revision: its servos, the engine and the rotors chosen.
  SimConfig liveConfig() const;
  QDoubleSpinBox* voltage_{nullptr};
  QThread simulation_thread_;
  SimulationWorker* worker_{nullptr};

  /// Runs `change` on the simulation's thread, after what was asked before (typed, unlike a slot
  /// named in a string).
  template <typename Change>
  void onSimulation(Change change);
};

}  // namespace dyret
