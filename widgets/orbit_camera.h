#pragma once

#include <QMatrix4x4>
#include <QVector3D>

namespace dyret {

/// A camera orbiting a target: yaw and pitch around it at a distance (world z up). Pure maths,
/// so it is tested without OpenGL.
class OrbitCamera {
 public:
  void reset();
  /// Drag in pixels: rotate (left button), pan (right button); wheel steps: zoom.
  void rotate(float dx_px, float dy_px);
  void pan(float dx_px, float dy_px, int viewport_height_px);
  void zoom(float wheel_steps);
  void setTarget(const QVector3D& target) { target_ = target; }

  QVector3D target() const { return target_; }
  QVector3D eye() const;
  float distance() const { return distance_; }
  QMatrix4x4 view() const;
  QMatrix4x4 projection(float aspect) const;

 private:
  float yaw_deg_{-55.0F};
  float pitch_deg_{22.0F};
  float distance_{1.8F};
  QVector3D target_{0.0F, 0.0F, 0.3F};
};

}  // namespace dyret
