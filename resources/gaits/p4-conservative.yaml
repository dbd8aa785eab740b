# The variable-complexity controller (paper P4) at its safe defaults: every parameter at the
# centre of its complexity window. Frequency has no centre in the complexity map; this preset
# takes the lowest of its range, 0.25 Hz.
format: dyret-gait/1
robot: dyret-2019
controller: variable_complexity
gait:
  ground_front_y_mm: 50
  ground_back_y_mm: -100
  air1_mm: [0, 75, 30]
  air2_mm: [0, 0, 50]
  air3_mm: [0, -75, 30]
  lift_duration: 0.175
  frequency_hz: 0.25
  wag_phase: 0
  wag_amplitude_x_mm: 0
  wag_amplitude_y_mm: 0
morphology: {femur_extension_mm: 0, tibia_extension_mm: 0}
