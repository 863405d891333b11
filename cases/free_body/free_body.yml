# A free elastic body spinning about an oblique axis while translating, with an internal
# deformation mode excited, hourglass control and artificial viscosity on: the conservative
# TLSPH momentum equation (seed eq. 19) and the leapfrog integrator conserve linear momentum
# exactly and angular momentum exactly in exact arithmetic (F P^T is symmetric and every pair
# force is antisymmetric). The test runs 1000 fixed steps and checks both to round-off.
title: free spinning and translating body
dimension: 3
solver:
  dt: 2.0e-6
  end_time: 2.0e-3             # 1000 steps
output:
  snapshot_interval: 0
  probe_interval: 0            # every step
bodies:
  - name: block
    spacing: 0.01
    material: {model: neo_hookean, density: 1100, young: 5.0e7, poisson: 0.45}
    hourglass: 0.05
    viscosity: {alpha: 1.0, beta: 1.0}
    geometry:
      - box: {min: [0, 0, 0], max: [0.12, 0.08, 0.06]}
    initial:
      # translation + rigid rotation omega = (20, -10, 30) rad/s + a shear pulse
      velocity: ["2 + (-10)*z - 30*y + 5*sin(30*y)",
                 "-1 + 30*x - 20*z",
                 "0.5 + 20*y - (-10)*x + 3*cos(40*x)"]
probes:
  - {name: momentum, type: momentum, body: block}
  - {name: energy, type: energy, body: block}
