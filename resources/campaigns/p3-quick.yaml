# P3 for a first look (and the tests): both voltages, 4 x 2, two seeds each; two individuals of
# the 14.8 V runs walk 3 times at both voltages.
format: dyret-campaign/1
name: p3-quick
base: ../experiments/p3-14v8.yaml
set: {threads: 1, population: 4, generations: 2}
grid:
  voltage: [14.8, 12]
  seed: [1, 2]
compare:
  - [voltage=14.8, voltage=12]
reevaluate:
  groups: [voltage=14.8]
  individuals: 2
  times: 3
  conditions:
    - {name: 14.8V, voltage: 14.8}
    - {name: 12V, voltage: 12}
