#pragma once

#include <QElapsedTimer>
#include <QThread>
#include <QTimer>
#include <QWidget>
#include <optional>

#include "engine/gait/gait_params.h"
#include "engine/model/morphology.h"

class QComboBox;
class QLabel;
class QProgressBar;
class QPushButton;

namespace dyret {

class EvolutionWorker;
class ParetoPlot;

/// Evolution in the workbench: start a run from a preset or a config file, pause, resume,
/// stop; progress, evaluations per second and ETA; the live Pareto and hypervolume plots of the
/// run file, refreshed every second (so a run the CLI is writing can be watched too).
class EvolutionDock : public QWidget {
  Q_OBJECT

 public:
  explicit EvolutionDock(QWidget* parent = nullptr);
  ~EvolutionDock() override;

  /// Shows (and keeps refreshing) a run file.
  void openRun(const QString& path);
  /// Starts a new run of a config file into `run_path`.
  void startRun(const QString& config_path, const QString& run_path);
  ParetoPlot* plot() const { return plot_; }
  QString runPath() const { return run_path_; }
  bool running() const { return running_; }
  /// Re-reads the run file now.
  void refresh();

 signals:
  /// A clicked individual, decoded: load it into the editor and the 3D view.
  void candidateSelected(const dyret::GaitParams& gait, const dyret::Morphology& morphology,
                         const QString& label);
  void message(const QString& text);

 private:
  void selectIndividual(qint64 id);
  void setRunning(bool running);

  QComboBox* preset_;
  QPushButton* start_;
  QPushButton* pause_;
  QPushButton* resume_;
  QPushButton* stop_;
  QProgressBar* progress_;
  QLabel* status_;
  ParetoPlot* plot_;
  QTimer refresh_timer_;
  QThread thread_;
  EvolutionWorker* worker_;
  QString run_path_;
  bool running_{false};
  bool stopped_for_good_{false};
  QElapsedTimer clock_;
  qint64 evaluations_at_start_{-1};
};

}  // namespace dyret
