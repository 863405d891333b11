# Contact performance (issue 4): two steel cubes 0.2 m (dp = 0.005, 64,000 particles and 9,128
# pinballs each) pressed together at 2 m/s closing speed, 60 steps with the cubes in contact
# from the first step; bench/run_contact_perf.sh reports the contact share of the step.
title: contact benchmark, two 3D cubes
dimension: 3
solver:
  end_time: 1.6e-5             # ~60 steps of 2.68e-7 s
  cfl: 0.3
output:
  snapshot_interval: 0
  probe_interval: 0
bodies:
  - name: a
    spacing: 0.005
    h_factor: 1.05
    material: {model: svk, density: 7800, young: 2.0e11, poisson: 0.3}
    geometry:
      - box: {min: [0, 0, 0], max: [0.2, 0.2, 0.2]}
    initial:
      velocity: ["1", "0", "0"]
  - name: b
    spacing: 0.005
    h_factor: 1.05
    material: {model: svk, density: 7800, young: 2.0e11, poisson: 0.3}
    geometry:
      - box: {min: [0.2, 0, 0], max: [0.4, 0.2, 0.2]}
    initial:
      velocity: ["-1", "0", "0"]
contact:
  method: lagrange
probes:
  - {name: contact, type: contact}
