# P1 for a first look (and the tests): the three objectives' runs, 4 x 2, two seeds each.
format: dyret-campaign/1
name: p1-quick
base: ../experiments/p1-multi.yaml
set: {threads: 1}
grid:
  objectives:
    - {name: speed, objectives: [speed], population: 4, generations: 2}
    - {name: stability, objectives: [stability], population: 4, generations: 2}
    - {name: speed+stability, objectives: [speed, stability], population: 4, generations: 2}
  seed: [1, 2]
