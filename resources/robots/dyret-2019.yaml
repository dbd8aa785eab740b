# DyRET from September 2019: the robot of papers P4-P6 and the one the hardware path drives.
format: dyret-robot/1
name: dyret-2019
description: "MX-64 at the coxa, MX-106 at femur and tibia; femur 0-50 mm, tibia 0-95 mm of
  extension; the controller from 2019-09-09 (no rear-leg offset, ground -487.5 - (femur +
  tibia) mm)"
urdf: dyret/dyret.urdf
servos: {coxa: MX-64, femur: MX-106, tibia: MX-106}
femur_extension_mm: [0, 50]
tibia_extension_mm: [0, 95]
tall_fraction: 0.8
# IMU and motion capture at 100 Hz; OptoForce 3-axis force sensors in the feet (100 Hz) and a
# depth camera pointing at the ground (6 Hz), as in P5-P6.
sensors: {imu_hz: 100, imu_noise: 0.01745, mocap_hz: 100, foot_force_sensors: true,
          terrain_camera: true}
controller: {ground_height_mm: dyret2019, rear_leg_offset_mm: 0, control_rate_hz: 50}
# What the hardware node writes since 2018-06 (hardware_manager.cpp setServoPIDs: P 8.0 at the
# coxa, 6.6 at femur and tibia, x 128; D 0.05 x 16 truncates to 0).
servo_p_gain: {protocol: 2, coxa: 1024, femur: 844, tibia: 844}
