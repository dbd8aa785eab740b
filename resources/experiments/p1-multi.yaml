# Thesis P1: multi-objective speed and stability, 32 x 8, fixed short legs.
format: dyret-experiment/1
robot: dyret-2018
problem: dyret
controller: high_level
morphology_genes: fixed
objectives: [speed, stability]
protocol: p1
population: 32
generations: 8
seed: 1
threads: 2
variation: {crossover: none, mutation: gaussian, sigma: 0.1667}
