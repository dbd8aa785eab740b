# Thesis P5 (base of the campaign): co-evolution of gait (high-level controller) and leg lengths
# on the 2019 robot, 8 x 8, speed and stability, 1.5 m there and back; the campaign sets the
# carpet. The settings follow P3's, which P5 built on.
format: dyret-experiment/1
robot: dyret-2019
problem: dyret
controller: high_level
morphology_genes: all
objectives: [speed, stability]
protocol: p3
surface: lab-carpet
population: 8
generations: 8
seed: 1
threads: 1
variation: {crossover: none, mutation: gaussian, sigma: 0.1667, sigma_decay: 0.05, sigma_min: 0.05}
