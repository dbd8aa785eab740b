#include "widgets/orbit_camera.h"

#include <QtMath>
#include <algorithm>

namespace dyret {

void OrbitCamera::reset() {
  *this = OrbitCamera{};
}

void OrbitCamera::rotate(float dx_px, float dy_px) {
  yaw_deg_ -= 0.4F * dx_px;
  pitch_deg_ = std::clamp(pitch_deg_ + 0.4F * dy_px, -5.0F, 89.0F);
}

void OrbitCamera::pan(float dx_px, float dy_px, int viewport_height_px) {
  // Move the target in the view plane, one pixel = the distance's share of the view height.
  const float scale =
      2.0F * distance_ * std::tan(qDegreesToRadians(22.5F)) / std::max(viewport_height_px, 1);
  const QVector3D forward = (target_ - eye()).normalized();
  const QVector3D right = QVector3D::crossProduct(forward, QVector3D(0, 0, 1)).normalized();
  const QVector3D up = QVector3D::crossProduct(right, forward).normalized();
  target_ += (-dx_px * right + dy_px * up) * scale;
}

void OrbitCamera::zoom(float wheel_steps) {
  distance_ = std::clamp(distance_ * std::pow(0.85F, wheel_steps), 0.3F, 30.0F);
}

QVector3D OrbitCamera::eye() const {
  const float yaw = qDegreesToRadians(yaw_deg_);
  const float pitch = qDegreesToRadians(pitch_deg_);
  return target_ + distance_ * QVector3D(std::cos(pitch) * std::cos(yaw),
                                         std::cos(pitch) * std::sin(yaw), std::sin(pitch));
}

QMatrix4x4 OrbitCamera::view() const {
  QMatrix4x4 m;
  m.lookAt(eye(), target_, QVector3D(0, 0, 1));
  return m;
}

QMatrix4x4 OrbitCamera::projection(float aspect) const {
  QMatrix4x4 m;
  m.perspective(45.0F, aspect, 0.02F, 100.0F);
  return m;
}

}  // namespace dyret
