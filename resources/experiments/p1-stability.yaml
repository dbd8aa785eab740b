# Thesis P1: single-objective stability, 8 x 16, fixed short legs.
format: dyret-experiment/1
robot: dyret-2018
problem: dyret
controller: high_level
morphology_genes: fixed
objectives: [stability]
protocol: p1
population: 8
generations: 16
seed: 1
threads: 2
variation: {crossover: none, mutation: gaussian, sigma: 0.1667}
