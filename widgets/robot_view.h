#pragma once

#include <QImage>
#include <QLabel>
#include <QOffscreenSurface>
#include <QOpenGLContext>
#include <QOpenGLFramebufferObject>
#include <QPoint>
#include <QWidget>
#include <memory>
#include <optional>

#include "engine/eval/live_readout.h"
#include "engine/sim/scene_snapshot.h"
#include "widgets/orbit_camera.h"

namespace dyret {

/// The 3D view: draws the latest SceneSnapshot (shaded primitives, the ground and its surface,
/// foot traces, contact markers) with an orbit/pan/zoom camera that can follow the robot, and a
/// readout of the walk being shown. It owns no simulation; whoever runs one hands it snapshots.
///
/// It draws with OpenGL into an offscreen framebuffer and shows the picture as an image in a
/// plain widget. A QOpenGLWidget would make Qt compose the whole main window with OpenGL at
/// every frame (a full-window texture and swap): with software OpenGL, as on a remote desktop, a
/// virtual machine or Xvfb, that composition cost 3/4 of the frame. Read back, the frame costs
/// the view's pixels once and the rest of the window stays a raster window.
class RobotView : public QWidget {
  Q_OBJECT

 public:
  explicit RobotView(QWidget* parent = nullptr);
  ~RobotView() override;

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
  void paintEvent(QPaintEvent* event) override;
  void mousePressEvent(QMouseEvent* event) override;
  void mouseMoveEvent(QMouseEvent* event) override;
  void wheelEvent(QWheelEvent* event) override;

 private:
  /// Makes the context current (creating it and the meshes the first time); false without GL.
  bool makeCurrent();
  void renderScene(int width_px, int height_px);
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

  std::unique_ptr<QOpenGLContext> context_;
  QOffscreenSurface surface_;
  std::unique_ptr<QOpenGLFramebufferObject> framebuffer_;
  QImage picture_;      ///< the last frame read back, top row first
  QString gl_failure_;  ///< why there is no OpenGL picture, once known
  unsigned meshes_{0};  ///< display lists: unit box, cylinder, sphere (made with the context)
};

}  // namespace dyret
