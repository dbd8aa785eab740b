#pragma once

// Eigen <-> Bullet conversions; with bullet_world.cpp the only place that includes Bullet.
#include <btBulletDynamicsCommon.h>

#include <Eigen/Geometry>

namespace dyret::bullet {

inline btVector3 toBt(const Eigen::Vector3d& v) {
  return btVector3(btScalar(v.x()), btScalar(v.y()), btScalar(v.z()));
}
inline Eigen::Vector3d toEigen(const btVector3& v) {
  return Eigen::Vector3d(v.x(), v.y(), v.z());
}

inline btQuaternion toBt(const Eigen::Quaterniond& q) {
  return btQuaternion(btScalar(q.x()), btScalar(q.y()), btScalar(q.z()), btScalar(q.w()));
}
inline Eigen::Quaterniond toEigen(const btQuaternion& q) {
  return Eigen::Quaterniond(q.w(), q.x(), q.y(), q.z());
}

inline btTransform toBt(const Eigen::Isometry3d& pose) {
  return btTransform(toBt(Eigen::Quaterniond(pose.rotation())),
                     toBt(Eigen::Vector3d(pose.translation())));
}
inline Eigen::Isometry3d toEigen(const btTransform& t) {
  Eigen::Isometry3d pose = Eigen::Isometry3d::Identity();
  pose.linear() = toEigen(t.getRotation()).normalized().toRotationMatrix();
  pose.translation() = toEigen(t.getOrigin());
  return pose;
}

}  // namespace dyret::bullet
