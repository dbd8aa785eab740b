# The three baseline terrains one after another, as the robot met them in its adaptation
# experiment (the operator changed the terrain twice): concrete, then sand, then gravel.
format: dyret-course/1
name: mixed
strips:
  - {surface: concrete, length_m: 6}
  - {surface: sand, length_m: 6}
  - {surface: gravel, length_m: 6}
