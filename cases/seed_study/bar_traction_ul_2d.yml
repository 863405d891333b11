# Seed fig. 3/4 and 7, reduced: the steel bar of bar_traction_ul.yml as a plane-strain strip
# (1 m x 0.1 m, 10 particles across, lateral edges free, so the strip's modulus is
# E' = E / (1 - nu^2)) under the same linear traction ramp, with the classic updated-Lagrangian
# SPH solid. At 10 across the tensile instability sets in near half the ramp in plain UL and with
# the corrected gradient alone; conservative smoothing joined to the corrected gradient keeps the
# strip on the analytical line (docs/seed_study.md). About 9 s a run.
title: steel strip, linear traction ramp, classic UL SPH, plane strain (seed fig. 3/7, reduced)
dimension: 2
solver:
  end_time: 7.8994e-3          # tr = 10 * 4 L / c of the 3D bar (c = sqrt(E / rho))
  cfl: 0.3
output:
  snapshot_interval: 0
  probe_interval: 1.0e-5
bodies:
  - name: bar
    kind: ul_solid
    spacing: 0.01
    h_factor: 1.3
    material: {model: linear_elastic, density: 7800, young: 2.0e11, poisson: 0.3}
    fracture: {critical_stretch: 0.5}    # detection only: UL pairs carry no force
    stabilisation: {type: none}
    geometry:
      - box: {min: [0, 0], max: [1.0, 0.1]}
    regions:
      roller: {box: {min: [-1, -1], max: [0.01, 1]}}   # one layer: x = dp/2
      end: {box: {min: [0.99, -1], max: [2, 1]}}      # one layer: x = L - dp/2
    constraints:
      - {region: roller, fixed: [1, 0]}
    loads:
      - {region: end, type: traction, value: [1.0e8, 0], ramp: "t / 7.8994e-3"}
probes:
  - {name: tip, type: point, body: bar, point: [1.0, 0.05], quantity: displacement}
  - {name: energy, type: energy, body: bar}
  - {name: bonds, type: bonds, body: bar}
