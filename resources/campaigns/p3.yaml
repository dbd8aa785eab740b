# Thesis P3: co-evolution of control and morphology at 14.8 V and at 12 V, 3 runs each, 8 x 8;
# the report compares the final populations (Mann-Whitney U + Holm, Cliff's delta, linear
# discriminants of the morphology and of the control genes).
format: dyret-campaign/1
name: p3
base: ../experiments/p3-14v8.yaml
set: {threads: 1}
grid:
  voltage: [14.8, 12]
  seed: [1, 2, 3]
compare:
  - [voltage=14.8, voltage=12]
# Then five individuals of the 14.8 V runs (spread along their front) walk 10 times at both
# voltages.
reevaluate:
  groups: [voltage=14.8]
  individuals: 5
  times: 10
  conditions:
    - {name: 14.8V, voltage: 14.8}
    - {name: 12V, voltage: 12}
