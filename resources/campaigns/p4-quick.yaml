# P4 for a first look (and the tests): complexity 0, 0.5 and 1, three seeds, 128 evaluations.
format: dyret-campaign/1
name: p4-quick
base: ../experiments/p4-complexity-05.yaml
set: {threads: 1, evaluations: 128}
grid:
  complexity: [0, 0.5, 1]
  seed: [1, 2, 3]
budgets: [64, 128]
compare:
  - [complexity=0, complexity=1]
