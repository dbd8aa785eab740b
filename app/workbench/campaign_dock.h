#pragma once

#include <QString>
#include <QThread>
#include <QTimer>
#include <QWidget>

class QLabel;
class QTabWidget;
class QTableWidget;

namespace dyret {

class CampaignReader;
struct CampaignSnapshot;

/// A campaign folder in the workbench: its runs (state, evaluations, hypervolume) and the
/// report's plots (hypervolume per group over evaluations, the budgets, the discriminants),
/// re-read every few seconds on a reader thread while runs are unfinished (a campaign the CLI
/// runs can be watched). Double-clicking a run opens it in the evolution dock.
class CampaignDock : public QWidget {
  Q_OBJECT

 public:
  explicit CampaignDock(QWidget* parent = nullptr);
  ~CampaignDock() override;

  /// Shows (and keeps refreshing) a campaign folder.
  void openCampaign(const QString& dir);
  QString campaignDir() const { return dir_; }
  /// Asks the reader thread to read the folder again.
  void refresh();
  QTableWidget* runTable() const { return table_; }
  QTabWidget* plotTabs() const { return plots_; }
  QString title() const;
  /// How many reads have reached the view (tests wait on it).
  int readsShown() const { return reads_shown_; }

 signals:
  /// A run of the campaign to show in the evolution dock.
  void openRunRequested(const QString& path);
  void message(const QString& text);

 private:
  void showSnapshot(const CampaignSnapshot& snapshot);

  QString dir_;
  QLabel* title_{nullptr};
  QLabel* summary_{nullptr};
  QTableWidget* table_{nullptr};
  QTabWidget* plots_{nullptr};
  QTimer timer_;
  QThread reader_thread_;
  CampaignReader* reader_{nullptr};
  int reads_shown_{0};
};

}  // namespace dyret
