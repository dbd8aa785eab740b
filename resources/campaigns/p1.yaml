# Thesis P1: single-objective speed, single-objective stability (8 x 16 each) and
# multi-objective speed and stability (32 x 8), gait only, three seeds each.
format: dyret-campaign/1
name: p1
base: ../experiments/p1-multi.yaml
set: {threads: 1}
grid:
  objectives:
    - {name: speed, objectives: [speed], population: 8, generations: 16}
    - {name: stability, objectives: [stability], population: 8, generations: 16}
    - {name: speed+stability, objectives: [speed, stability], population: 32, generations: 8}
  seed: [1, 2, 3]
