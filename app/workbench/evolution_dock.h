#pragma once

#include <QElapsedTimer>
#include <QThread>
#include <QTimer>
#include <QWidget>
#include <optional>

#include "engine/eval/calibration.h"
#include "engine/gait/gait_params.h"
#include "engine/io/gait_file.h"
#include "engine/model/morphology.h"
#include "widgets/plot_data.h"

class QLabel;
class QProgressBar;
class QPushButton;

namespace dyret {

class EvolutionWorker;
class ParetoPlot;
class RunReader;
class TransferWorker;
struct RunFileSummary;

/// Evolution in the workbench: start a run from a preset or a config file (through the new-run
/// form), pause, resume, stop; progress, evaluations per second and ETA; the live Pareto and
/// hypervolume plots of the run file, re-read every second on a reader thread (so a run the CLI
/// is writing can be watched too, and the UI thread never waits for the file). Check transfer
/// walks the shown run's front in both physics engines on a thread of its own and colours the
/// plot by how far apart they walked.
class EvolutionDock : public QWidget {
  Q_OBJECT

 public:
  explicit EvolutionDock(QWidget* parent = nullptr);
  ~EvolutionDock() override;

  /// Shows (and keeps refreshing) a run file.
  void openRun(const QString& path);
  /// Starts a new run of a config file into `run_path`.
  void startRun(const QString& config_path, const QString& run_path);
  /// Starts a new run of a config text (`source` names it in messages) into `run_path`.
  void startRunFromText(const QString& config_text, const QString& source, const QString& run_path);
  /// Opens the new-run form; starts the run it describes.
  void showNewRunForm();
  ParetoPlot* plot() const { return plot_; }
  QProgressBar* progressBar() const { return progress_; }
  /// The last individual clicked, as the gait file an export writes (with provenance).
  const std::optional<GaitFile>& selectedFile() const { return selected_file_; }
  QString runPath() const { return run_path_; }
  bool running() const { return running_; }
  /// A robot run is writing its file: New run and Resume wait for it (one writer at a time).
  void setRobotRunActive(bool active);
  /// Fitted parameters for the runs started here from now on (none: uncalibrated).
  void setCalibration(const std::optional<dyret::Calibration>& calibration) {
    calibration_ = calibration;
  }
  /// Asks the reader thread to re-read the run file; the plots update when it is read.
  void refresh();
  /// Walks the shown run's front in both physics engines (as `dyret-cli transfer`), `times`
  /// walks each; Check transfer does it with 3. The walks are kept in the run file.
  void checkTransfer(int times = 3);
  bool checkingTransfer() const { return checking_; }
  /// How many reads of the run file have reached the plots (tests wait on it).

 signals:
  /// A clicked individual, decoded: load it into the editor and the 3D view.
  void candidateSelected(const dyret::GaitParams& gait, const dyret::Morphology& morphology,
                         const QString& label);
  void message(const QString& text);
  /// A run made here starts writing its file (the window remembers it in Recent runs).
  void runStarted(const QString& path);

 private:
  void selectIndividual(qint64 id);
  void showLoaded(const QString& path, const PlotData& data, const RunFileSummary& summary);
  void setRunning(bool running);
  void setChecking(bool checking);
  bool resumable() const;

  QPushButton* start_;
  QPushButton* pause_;
  QPushButton* resume_;
  QPushButton* stop_;
  QPushButton* check_;
  QProgressBar* progress_;
  QLabel* status_;
  ParetoPlot* plot_;
  QTimer refresh_timer_;
  QThread thread_;
  EvolutionWorker* worker_;
  QThread reader_thread_;
  RunReader* reader_;
  QThread transfer_thread_;
  TransferWorker* transfer_;
  bool checking_{false};
  bool shown_walks_{false};  ///< the shown run is a DyRET run, which a transfer check can walk
  bool refresh_again_{false};
  qint64 shown_evaluations_{-1};
  int shown_generations_{-1};
  std::vector<PlotDisagreement> shown_disagreement_;
  QString run_path_;
  bool running_{false};
  bool robot_run_active_{false};
  std::optional<Calibration> calibration_;
  bool shown_finished_{false};  ///< of the run file as last read
  QString shown_writer_;        ///< another process writing it, as last read
  bool stopped_for_good_{false};
  bool ended_here_{false};  ///< Stop pressed: resumed from the CLI or File > Open run only
  std::optional<GaitFile> selected_file_;
  QElapsedTimer clock_;
  qint64 evaluations_at_start_{-1};
};

}  // namespace dyret
