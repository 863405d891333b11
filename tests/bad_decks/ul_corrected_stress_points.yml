# expect: key 'bodies[0].stabilisation.corrected_gradient': does not join type stress_points
dimension: 2
solver: {end_time: 1.0e-3}
output: {snapshot_interval: 0}
bodies:
  - name: b
    kind: ul_solid
    spacing: 0.01
    material: {model: linear_elastic, density: 1000, young: 1.0e6, poisson: 0.3}
    stabilisation: {type: stress_points, corrected_gradient: true}
    geometry:
      - box: {min: [0, 0], max: [0.1, 0.05]}
