# A fast gait evolved in simulation, the kind the robot never matched: P1's set-up (high-level
# controller, short legs, speed alone, dyret-2018) from resources/experiments/p1-speed.yaml with
# population 16 and generations 40 (seed 1), the fastest of the 640 evaluations (individual 355,
# generation 22): 12.3 m/min on P1's protocol, short quick steps at 2 Hz. The robot's fastest P2
# gait made 5.3. MuJoCo walks it about 40 % slower than Bullet (evaluate --physics both), and
# bench's time-step convergence table has it beside the P2 gaits.
format: dyret-gait/1
robot: "dyret-2018"
controller: high_level
gait:
  step_length_mm: 77.69417741811625
  step_height_mm: 56.54782594104719
  step_smoothing_mm: 30.394724367368557
  frequency_hz: 1.9824426054893527
  lift_duration: 0.12191060428918413
  wag_phase: 0.0906637219732157
  wag_amplitude_x_mm: 49.14220808823014
  wag_amplitude_y_mm: 1.677633312048732
morphology:
  femur_extension_mm: 0
  tibia_extension_mm: 0
provenance:
  run: "resources/experiments/p1-speed.yaml, population 16, generations 40"
  individual: 355
  generation: 22
  objectives:
    speed: 12.251616988589312
  date: "2026-12-23T15:53:50Z"
  tool: "dyret-workbench 0.1.0"
