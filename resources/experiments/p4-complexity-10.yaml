# Thesis P4: the variable-complexity controller at complexity 1.0 in simulation, population by
# the complexity rule (8 at 0 ... 64 at 1), 8192 evaluations, 1 m forward (forward axis only).
format: dyret-experiment/1
robot: dyret-2019
problem: dyret
controller: variable_complexity
complexity: 1.0
morphology_genes: all
objectives: [speed, stability]
protocol: p4
population_by_complexity: true
evaluations: 8192
seed: 1
threads: 2
variation: {crossover: none, mutation: gaussian, sigma: 0.1667}
