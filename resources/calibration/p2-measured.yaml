# The thesis' paper P2, Table 2: the hand-designed gaits walked by DyRET (dyret-2018), 1.5 m
# forward then back, speed mean [min, max] in m/min. Short = no extension, tall = 80 % of both
# ranges. Lab cells: 10 walks each; garage (smooth concrete, about +4 degrees C): 2; winter
# footpath (compacted snow, ice and gravel): 3. Calibrate on these; the other papers' findings
# are for validation only.
format: dyret-measurements/1
source: "Nygaard et al., paper P2 (thesis 2020), Table 2"
robot: dyret-2018
protocol: p3
cells:
  - {condition: "lab carpet, 15 V", label: "short, base", gait: ../gaits/p2-base.yaml, morphology: short, voltage: 15, surface: lab-carpet, n: 10, mean: 3.252, min: 3.161, max: 3.319}
  - {condition: "lab carpet, 15 V", label: "tall, base", gait: ../gaits/p2-base.yaml, morphology: tall, voltage: 15, surface: lab-carpet, n: 10, mean: 3.135, min: 2.936, max: 3.186}
  - {condition: "lab carpet, 15 V", label: "tall, extended", gait: ../gaits/p2-extended.yaml, morphology: tall, voltage: 15, surface: lab-carpet, n: 10, mean: 5.283, min: 5.188, max: 5.388}
  - {condition: "lab carpet, 10 V", label: "short, base", gait: ../gaits/p2-base.yaml, morphology: short, voltage: 10, surface: lab-carpet, n: 10, mean: 2.902, min: 2.784, max: 3.019}
  - {condition: "lab carpet, 10 V", label: "tall, base", gait: ../gaits/p2-base.yaml, morphology: tall, voltage: 10, surface: lab-carpet, n: 10, mean: 1.884, min: 1.759, max: 1.977}
  - {condition: "lab carpet, 10 V", label: "tall, extended", gait: ../gaits/p2-extended.yaml, morphology: tall, voltage: 10, surface: lab-carpet, n: 10, mean: 2.326, min: 1.893, max: 2.647}
  - {condition: "garage (concrete)", label: "short, base", gait: ../gaits/p2-base.yaml, morphology: short, voltage: 15, surface: garage-concrete, n: 2, mean: 0.909, min: 0.892, max: 0.926}
  - {condition: "garage (concrete)", label: "tall, base", gait: ../gaits/p2-base.yaml, morphology: tall, voltage: 15, surface: garage-concrete, n: 2, mean: 0.856, min: 0.838, max: 0.874}
  - {condition: "garage (concrete)", label: "tall, extended", gait: ../gaits/p2-extended.yaml, morphology: tall, voltage: 15, surface: garage-concrete, n: 2, mean: 1.229, min: 1.181, max: 1.278}
  - {condition: "footpath (snow/ice/gravel)", label: "short, base", gait: ../gaits/p2-base.yaml, morphology: short, voltage: 15, surface: winter-footpath, n: 3, mean: 0.572, min: 0.561, max: 0.583}
  - {condition: "footpath (snow/ice/gravel)", label: "tall, base", gait: ../gaits/p2-base.yaml, morphology: tall, voltage: 15, surface: winter-footpath, n: 3, mean: 0.495, min: 0.486, max: 0.513}
  - {condition: "footpath (snow/ice/gravel)", label: "tall, extended", gait: ../gaits/p2-extended.yaml, morphology: tall, voltage: 15, surface: winter-footpath, n: 3, mean: 0.416, min: 0.368, max: 0.444}
