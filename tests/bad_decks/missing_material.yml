# expect: missing required key 'bodies[0].material'
dimension: 2
solver: {end_time: 1.0e-3}
output: {snapshot_interval: 0}
bodies:
  - name: b
    spacing: 0.01
    geometry:
      - box: {min: [0, 0], max: [0.1, 0.05]}
