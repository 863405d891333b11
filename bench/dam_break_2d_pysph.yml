# Benchmark: PySPH's examples/dam_break_2d.py set-up in sphfsi (column 1 x 2 m, container
# 4 x 4 m, dx = 0.03, h = 1.3 dx, c0 = 10 sqrt(2 g H) = 62.6 m/s), 0.5 s simulated, no output.
# Walls: 3 layers (PySPH uses 2 with its own boundary scheme).
title: dam break 2D, PySPH-equivalent benchmark
dimension: 2
gravity: [0, -9.81]
solver:
  end_time: 0.5
output:
  snapshot_interval: 0
  probe_interval: 0.01
bodies:
  - name: water
    kind: fluid
    spacing: 0.03
    h_factor: 1.3
    material: {density: 1000, sound_speed: 62.64}
    geometry:
      - box: {min: [0, 0], max: [1.0, 2.0]}
  - name: tank
    kind: wall
    spacing: 0.03
    geometry:
      - box: {min: [-0.09, -0.09], max: [4.09, 4.0]}
      - box: {min: [0, 0], max: [4.0, 4.5]}
        subtract: true
probes:
  - {name: front, type: front, body: water}
