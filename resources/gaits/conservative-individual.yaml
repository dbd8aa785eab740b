# The "conservative individual" the robot walked with in the terrain-adaptation work (paper P6),
# on the shortest legs, where its morphology-dependent extra air height is 0 and its spline
# scaling 1.0. Values outside the evolution windows (0.2 Hz, 100 mm air height, 75 mm wag) are
# hand-designed; the robot's 2019 ground-height rule applies.
format: dyret-gait/1
robot: dyret-2019
controller: variable_complexity
gait:
  ground_front_y_mm: 50
  ground_back_y_mm: -80
  air1_mm: [0, 50, 50]
  air2_mm: [0, -15, 100]
  air3_mm: [0, -80, 50]
  lift_duration: 0.15
  frequency_hz: 0.2
  wag_phase: 0.05
  wag_amplitude_x_mm: 25
  wag_amplitude_y_mm: 75
  spline_scaling: 1.0
morphology: {femur_extension_mm: 0, tibia_extension_mm: 0}
ground_height_mm: dyret2019
