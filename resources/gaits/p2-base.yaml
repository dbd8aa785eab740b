# The hand-designed "base gait" of the thesis' paper P2 (high-level controller), on the short
# morphology. Theoretical speed 185 mm x 0.275 Hz = 3.05 m/min.
format: dyret-gait/1
robot: dyret-2018
controller: high_level
gait: {step_length_mm: 185, step_height_mm: 75, step_smoothing_mm: 50, frequency_hz: 0.275,
       lift_duration: 0.2, wag_phase: 0.0, wag_amplitude_x_mm: 15, wag_amplitude_y_mm: 10}
morphology: {femur_extension_mm: 0, tibia_extension_mm: 0}
