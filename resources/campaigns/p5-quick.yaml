# P5 for a first look (and the tests): both carpets, 4 x 2, two seeds each; two individuals per
# carpet walk 3 times on concrete and on sand.
format: dyret-campaign/1
name: p5-quick
base: ../experiments/p5-carpets.yaml
set: {population: 4, generations: 2}
grid:
  surface: [lab-carpet, soft-carpet]
  seed: [1, 2]
compare:
  - [surface=lab-carpet, surface=soft-carpet]
reevaluate:
  individuals: 2
  times: 3
  conditions:
    - {name: concrete, surface: concrete}
    - {name: sand, surface: sand}
