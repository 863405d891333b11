# expect: key 'coupling.radius_factor'
dimension: 2
gravity: [0, -9.81]
output: {snapshot_interval: 0}
solver: {end_time: 1.0e-3}
coupling: {method: pinball, radius_factor: 0}
bodies:
  - name: water
    kind: fluid
    spacing: 0.01
    material: {density: 1000, sound_speed: 10}
    geometry:
      - box: {min: [0, 0], max: [0.1, 0.1]}
  - name: plate
    spacing: 0.01
    material: {model: linear_elastic, density: 1000, young: 1.0e6, poisson: 0.3}
    geometry:
      - box: {min: [0, -0.03], max: [0.1, 0]}
