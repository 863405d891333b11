# The cantilever plate of plate_10_030.yml (L/H = 10, nu = 0.3, H/dp = 10) run in 3D: a strip of
# 4 particles across (z = -0.004 .. 0.004 m) whose particles all move in the x-y plane (v_z held at
# zero: the `free` region's rollers; the clamp holds every component), so the 3D model (its kernel,
# bonds, quadratic fits across the strip's free lateral faces and 3D stresses) must reproduce the
# plane-strain continuum period of the strip, 0.268354 s (tools/plate_modes.py; the check computes
# it from this deck). cases/README.md "plate_periods". `sphfsi check` warns of the 4 particles
# across: the strip's width does not bend (every particle is on z rollers).
title: cantilever plate period in 3D (plane strain by rollers), L/H = 10, nu = 0.3
dimension: 3
solver:
  end_time: 0.577             # two periods and a little
  integrator: leapfrog
output:
  snapshot_interval: 0
  probe_interval: 0.000134
bodies:
  - name: plate
    spacing: 0.002
    material: {model: svk, density: 1000, young: 2e+06, poisson: 0.3}
    geometry:
      - box: {min: [-0.051, -0.01, -0.004], max: [0.201, 0.01, 0.004]}
    regions:
      clamp: {box: {min: [-1, -1, -1], max: [0, 1, 1]}}   # the column on x = 0 and the clamp zone
      free: {box: {min: [0.001, -1, -1], max: [1, 1, 1]}}
    constraints:
      - {region: clamp, fixed: [1, 1, 1]}
      - {region: free, fixed: [0, 0, 1]}   # plane strain: every free particle on z rollers
    initial:
      velocity:
        - 0
        - "0.04683 * ((sin(1.875) + sinh(1.875)) * (cos(9.328358209 * x) - cosh(9.328358209 * x)) - (cos(1.875) + cosh(1.875)) * (sin(9.328358209 * x) - sinh(9.328358209 * x))) / (2 * (cos(1.875) * sinh(1.875) - sin(1.875) * cosh(1.875))) * step(x)"
        - 0
probes:
  - {name: tip, type: point, body: plate, point: [0.2, 0, 0], quantity: displacement}
  - {name: energy, type: energy, body: plate}
