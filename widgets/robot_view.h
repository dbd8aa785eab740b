#pragma once

#include <QLabel>
#include <QOpenGLWidget>
#include <QPainter>
#include <QPoint>
#include <optional>

#include "engine/eval/live_readout.h"
#include "engine/sim/scene_snapshot.h"
#include "widgets/orbit_camera.h"

namespace dyret {

/// The 3D view: draws the latest SceneSnapshot (shaded primitives, the ground and its surface,
/// foot traces, contact markers) with an orbit/pan/zoom camera that can follow the robot, and a
/// readout of the walk being shown. It owns no simulation; whoever runs one hands it snapshots.
class RobotView : public QOpenGLWidget {
  Q_OBJECT

 public:
  explicit RobotView(QWidget* parent = nullptr);

  void setFollowRobot(bool follow) { follow_ = follow; }
  const OrbitCamera& camera() const { return camera_; }
  /// Frames drawn so far (for the responsiveness measurement).
  long framesDrawn() const { return frames_; }
  const SceneSnapshot* scene() const { return scene_ ? &*scene_ : nullptr; }
  const LiveReadout& readout() const { return readout_; }

 public slots:
  void showScene(const dyret::SceneSnapshot& scene, const dyret::LiveReadout& readout);
  void resetView();

 protected:
  void initializeGL() override;
  void resizeGL(int width, int height) override;
  void paintGL() override;
  void mousePressEvent(QMouseEvent* event) override;
  void mouseMoveEvent(QMouseEvent* event) override;
  void wheelEvent(QWheelEvent* event) override;

 private:
  unsigned meshes_{0};  ///< display lists: unit box, cylinder, sphere (made in initializeGL)
  void drawGround();
  void drawShape(const SceneShape& shape);
  void updateReadout();

  OrbitCamera camera_;
  std::optional<SceneSnapshot> scene_;
  LiveReadout readout_;
  bool follow_{true};
  QPoint last_mouse_;
  QLabel* readout_label_;
  long frames_{0};
};

}  // namespace dyret
