# expect: missing required key 'bodies[0].geometry[0].box.min'
dimension: 2
solver: {end_time: 1.0e-3}
output: {snapshot_interval: 0}
bodies:
  - name: b
    spacing: 0.01
    material: {model: svk, density: 1000, young: 1.0e6, poisson: 0.3}
    geometry:
      - box: {max: [0.1, 0.05]}
