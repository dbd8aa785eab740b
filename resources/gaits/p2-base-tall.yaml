# The P2 base gait on the "tall" morphology of dyret-2018: 80 % of both extension ranges
# (femur 0-25, tibia 0-95 mm: 20 / 76 mm).
format: dyret-gait/1
robot: dyret-2018
controller: high_level
gait: {step_length_mm: 185, step_height_mm: 75, step_smoothing_mm: 50, frequency_hz: 0.275,
       lift_duration: 0.2, wag_phase: 0.0, wag_amplitude_x_mm: 15, wag_amplitude_y_mm: 10}
morphology: {femur_extension_mm: 20, tibia_extension_mm: 76}
