# DyRET as it was for the thesis' papers P1-P3 (until September 2019).
format: dyret-robot/1
name: dyret-2018
description: "Three MX-64AT per leg; femur 185-210 mm, tibia 255-350 mm; the controller of
  2016-2019-09 (rear legs 30 mm further back, ground -430 - 0.8 (femur + tibia) mm)"
# dyret.urdf with the MX-64AT's mass at the femur and knee (4.942 kg in all).
urdf: dyret/dyret-2018.urdf
servos: {coxa: MX-64AT, femur: MX-64AT, tibia: MX-64AT}
femur_extension_mm: [0, 25]
tibia_extension_mm: [0, 95]
tall_fraction: 0.8
# An Xsens MTi-30 at 100 Hz (noise as the robot's Gazebo model) and motion capture at 100 Hz; the
# foot force sensors and the depth camera came with the 2019 robot (P5-P6).
sensors: {imu_hz: 100, imu_noise: 0.01745, mocap_hz: 100, foot_force_sensors: false,
          terrain_camera: false}
# gaitController.cpp and BSplineGait.cpp: rearLegOffset = -30 in every commit until 2019-09-09;
# a new pose once at least 0.033 s have passed (about 30 Hz, from 2018-11-02; 50 Hz from 2019).
# In January 2018 (P2) the loop was not throttled (four IK service calls a pose) and its rate was
# not recorded; at 50 or 125 Hz P2's calibrated lab cells walk within 7 % of 30 Hz's (5 seeds).
# BSplineGait.cpp of 2017-12-29 to 2018-10-02 takes the gait's liftDuration but times the spline
# with groundPercentGoal = 0.90: every foot is lifted for 10 % of the period, whatever the gait
# says (P2's gaits said 20 %).
controller: {ground_height_mm: thesis, rear_leg_offset_mm: -30, control_rate_hz: 30,
             fixed_lift_duration: 0.1}
# The gains of P2 (January 2018): the servos ran the Protocol 1.0 firmware until 2018-04-25
# (dyret_hardware dynamixel_server.cpp: PROTOCOL_VERSION 1.0, P written to register 28), and the
# controller of 2017-11 to 2018-05 wrote its dynamic_reconfigure defaults
# (cfg/gaitControllerParams.cfg: coxa P 86, femur 32, tibia 36; I 0; D 10, i.e. Kd = 0.04,
# under 0.1 PWM count at walking speeds, left out). From 2018-06 (P3) the same robot ran
# Protocol 2.0 at coxa 512, femur and tibia 844.
servo_p_gain: {protocol: 1, coxa: 86, femur: 32, tibia: 36}
