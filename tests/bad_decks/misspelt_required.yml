# expect: unknown key 'bodies[0].material.youngs' (did you mean 'young'?)
dimension: 2
solver: {end_time: 1.0e-3}
output: {snapshot_interval: 0}
bodies:
  - name: b
    spacing: 0.01
    material: {model: svk, density: 1000, youngs: 1.0e6, poisson: 0.3}
    geometry:
      - box: {min: [0, 0], max: [0.1, 0.05]}
