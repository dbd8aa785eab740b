# Terrains the baseline never walked between ones it did: grass-like soft ground and soft
# carpet, with a patch of sand across the path in the grass.
format: dyret-course/1
name: mixed-unseen
strips:
  - {surface: concrete, length_m: 4}
  - {surface: grass, length_m: 5}
  - {surface: soft-carpet, length_m: 4}
  - {surface: gravel, length_m: 4}
boxes:
  - {surface: sand, x_m: [-1.5, 1.5], y_m: [6, 7]}
