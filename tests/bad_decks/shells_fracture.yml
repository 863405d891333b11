# expect: shells cannot be combined with fracture
dimension: 2
solver: {end_time: 1.0e-3}
output: {snapshot_interval: 0}
bodies:
  - name: b
    spacing: 0.01
    material: {model: svk, density: 1000, young: 1.0e6, poisson: 0.3}
    geometry:
      - disc: {center: [0, 0.1], radius: 0.05, packing: shells}
    fracture: {critical_stretch: 0.1}
