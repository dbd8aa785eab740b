# Thesis P3: co-evolution of gait (high-level controller, 8 genes) and leg lengths (femur 0-25,
# tibia 0-95 mm) at 12 V: 8 x 8, speed and stability, sigma 1/6 decaying 0.05 per generation to
# 0.05, 1.5 m there and back.
format: dyret-experiment/1
robot: dyret-2018
problem: dyret
controller: high_level
morphology_genes: all
objectives: [speed, stability]
protocol: p3
surface: lab-carpet
voltage: 12
population: 8
generations: 8
seed: 1
threads: 2
variation: {crossover: none, mutation: gaussian, sigma: 0.1667, sigma_decay: 0.05, sigma_min: 0.05}
