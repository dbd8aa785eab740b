# dyret-2018 on lab carpet, fitted to the lab cells of P2 (Table 2) by
#   dyret-cli calibrate resources/calibration/p2-measured.yaml --surfaces lab-carpet \
#     --fit friction,contact_stiffness,servo_backlash --seeds 3 --evaluations 60 --threads 2 \
#     --out resources/calibration/p2-lab-carpet.yaml
# (loss 0.0578 -> 0.0188, 6 min on 2 cores). A soft carpet (3.3 kN/m per foot against the
# preset's 30) with less grip; backlash 0.002 rad, a third of the MX-64's 0.33 degree.
# The field surfaces are not in it: friction and stiffness do not bring their cells near the
# robot (README, fidelity).
format: dyret-calibration/1
robot: "dyret-2018"
fitted_on: "resources/calibration/p2-measured.yaml (cells on lab-carpet)"
surfaces:
  "lab-carpet": {friction: 0.607385173304303, contact_stiffness_n_per_m: 3274.511937913564}
sim: {servo_backlash_rad: 0.0019783073167874365}
