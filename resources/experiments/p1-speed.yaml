# Thesis P1: single-objective speed (the same NSGA-II with one objective), high-level controller
# with the P1 set-up: fixed short legs, 1 m there and back, 8 x 16.
format: dyret-experiment/1
robot: dyret-2018
problem: dyret
controller: high_level
morphology_genes: fixed
objectives: [speed]
protocol: p1
population: 8
generations: 16
seed: 1
threads: 2
variation: {crossover: none, mutation: gaussian, sigma: 0.1667}
