#pragma once

#include <QMainWindow>
#include <QString>
#include <memory>

namespace dyret {
class RobotModel;
class RobotSummaryWidget;

/// The workbench window: wiring only; behaviour lives in the engine and the widgets.
class MainWindow : public QMainWindow {
  Q_OBJECT

 public:
  /// Opens the robot at `urdf_path`; shows the reason in the window when it cannot be loaded.
  explicit MainWindow(const QString& urdf_path, QWidget* parent = nullptr);
  ~MainWindow() override;

  /// The loaded robot, or null when loading failed.
  const RobotModel* robot() const { return robot_.get(); }
  RobotSummaryWidget* robotSummary() const { return summary_; }

 private:
  std::unique_ptr<RobotModel> robot_;
  RobotSummaryWidget* summary_;
};

}  // namespace dyret
