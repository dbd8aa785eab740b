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
# gaitController.cpp and BSplineGait.cpp: rearLegOffset = -30 in every commit until 2019-09-09;
# a new pose once at least 0.033 s have passed (about 30 Hz; 50 Hz from 2019).
controller: {ground_height_mm: thesis, rear_leg_offset_mm: -30, control_rate_hz: 30}
