# Steel bar under a traction that grows linearly in time (seed paper, fig. 3).
# Square section a x a, length L; the x = 0 face slides on a roller (u_x = 0), the x = L face
# carries the traction t(t) = t0 * t / tr. tr is 10 periods 4L/c of the first longitudinal mode,
# so at t = tr the end displacement equals the static value t0 L' / E exactly in 1D theory
# (L' = distance from the roller layer to the loaded layer).
title: steel bar, linear traction ramp (seed fig. 3)
dimension: 3
solver:
  end_time: 7.8994e-3          # tr = 10 * 4 L / c, c = sqrt(E / rho) = 5063.7 m/s
  cfl: 0.3
output:
  snapshot_interval: 7.8994e-4
  probe_interval: 1.0e-5
bodies:
  - name: bar
    spacing: 0.01
    h_factor: 1.3
    material: {model: svk, density: 7800, young: 2.0e11, poisson: 0.3}
    geometry:
      - box: {min: [0, 0, 0], max: [1.0, 0.1, 0.1]}
    regions:
      roller: {box: {min: [-1, -1, -1], max: [0.01, 1, 1]}}   # one layer: x = dp/2
      end: {box: {min: [0.99, -1, -1], max: [2, 1, 1]}}      # one layer: x = L - dp/2
    constraints:
      - {region: roller, fixed: [1, 0, 0]}
    loads:
      - {region: end, type: traction, value: [1.0e8, 0, 0], ramp: "t / 7.8994e-3"}
probes:
  - {name: tip, type: point, body: bar, point: [1.0, 0.05, 0.05], quantity: displacement}
  - {name: energy, type: energy, body: bar}
  - {name: reaction, type: reaction, body: bar, region: roller}
