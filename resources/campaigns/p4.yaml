# Thesis P4: the variable-complexity controller at complexity 0 ... 1 in steps of 0.1, 25 runs
# each, 8192 evaluations, population by the complexity rule (8 at 0 ... 64 at 1); the report
# ranks the complexities at the budgets 64 ... 8192 (about 125 core-hours here: use --jobs, or
# --mpi on a cluster).
format: dyret-campaign/1
name: p4
base: ../experiments/p4-complexity-05.yaml
set: {threads: 1, evaluations: 8192}
grid:
  complexity: {from: 0, to: 1, step: 0.1}
  seed: {from: 1, to: 25, step: 1}
budgets: [64, 128, 512, 2048, 8192]
compare:
  - [complexity=0, complexity=1]
