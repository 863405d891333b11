# expect: check the spacing's units
dimension: 3
solver: {end_time: 1.0e-3}
output: {snapshot_interval: 0}
bodies:
  - name: beam
    spacing: 1.0e-6        # micrometres where millimetres were meant
    material: {model: svk, density: 7800, young: 2.0e11, poisson: 0.3}
    geometry:
      - box: {min: [0, 0, 0], max: [1.0, 0.1, 0.1]}
