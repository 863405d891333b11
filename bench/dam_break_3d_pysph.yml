# Benchmark: PySPH's examples/dam_break_3d.py set-up in sphfsi (SPHERIC Test 2 geometry of
# pysph/examples/_db_geometry.py: tank 3.22 x 1.0 x 1.0 m open at the top, water 1.228 x 1.0 x
# 0.55 m, box 0.16 x 0.4 x 0.161 m centred on x = 2.5), dx = 0.02, h = 1.3 dx,
# c0 = 10 sqrt(2 g 0.55) = 32.85 m/s, no output. The fluid lattice is PySPH's: 61 x 50 x 27
# (z top 0.549: 27 layers, as PySPH's 0 < z <= 0.55 on its grid). Walls: 3 layers, open top,
# and the box (PySPH: 2 layers and the box, its own boundary scheme). bench/fluid_perf.md.
title: dam break 3D, PySPH-equivalent benchmark
dimension: 3
gravity: [0, 0, -9.81]
solver:
  end_time: 0.1
output:
  snapshot_interval: 0
  probe_interval: 0.01
bodies:
  - name: water
    kind: fluid
    spacing: 0.02
    h_factor: 1.3
    material: {density: 1000, sound_speed: 32.85}
    geometry:
      - box: {min: [0, -0.5, 0], max: [1.228, 0.5, 0.549]}
  - name: tank
    kind: wall
    spacing: 0.02
    geometry:
      - box: {min: [-0.06, -0.56, -0.06], max: [3.28, 0.56, 1.0]}
      - box: {min: [0, -0.5, 0], max: [3.22, 0.5, 1.1]}
        subtract: true
      - box: {min: [2.42, -0.2, 0], max: [2.58, 0.2, 0.161]}
probes:
  - {name: front, type: front, body: water}
