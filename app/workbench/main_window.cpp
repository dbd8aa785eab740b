#include "app/workbench/main_window.h"

#include <QAction>
#include <QApplication>
#include <QMenuBar>
#include <QStatusBar>

#include "engine/core/error.h"
#include "engine/model/morphology.h"
#include "engine/model/urdf_loader.h"
#include "widgets/robot_summary_widget.h"

namespace dyret {

MainWindow::MainWindow(const QString& urdf_path, QWidget* parent)
    : QMainWindow(parent), summary_(new RobotSummaryWidget(this)) {
  setCentralWidget(summary_);
  resize(1100, 700);

  QMenu* file_menu = menuBar()->addMenu(tr("&File"));
  QAction* quit = file_menu->addAction(tr("&Quit"));
  quit->setShortcut(QKeySequence::Quit);
  connect(quit, &QAction::triggered, this, &QWidget::close);

  try {
    robot_ = std::make_unique<RobotModel>(loadRobotModel(urdf_path.toStdString()));
    summary_->showRobot(*robot_, Morphology{}, urdf_path);
    setWindowTitle(tr("DyRET Workbench — %1").arg(QString::fromStdString(robot_->name())));
    statusBar()->showMessage(
        tr("Simulation: %1 loaded").arg(QString::fromStdString(robot_->name())));
  } catch (const Error& e) {
    setWindowTitle(tr("DyRET Workbench"));
    statusBar()->showMessage(QString::fromStdString(e.what()));
  }
}

MainWindow::~MainWindow() = default;

}  // namespace dyret
