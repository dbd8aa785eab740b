# Thesis P5: co-evolution on two carpets of different hardness (lab carpet, soft carpet),
# three runs each, 8 x 8, on the 2019 robot.
format: dyret-campaign/1
name: p5
base: ../experiments/p5-carpets.yaml
grid:
  surface: [lab-carpet, soft-carpet]
  seed: [1, 2, 3]
compare:
  - [surface=lab-carpet, surface=soft-carpet]
# Then the evolved individuals (five per carpet, spread along the front) walk 10 times on two
# other surfaces, to test how they generalise.
reevaluate:
  individuals: 5
  times: 10
  conditions:
    - {name: concrete, surface: concrete}
    - {name: sand, surface: sand}
