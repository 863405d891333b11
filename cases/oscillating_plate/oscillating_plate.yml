# Oscillating cantilever plate (Gray, Monaghan & Swift 2001, CMAME 190). Plane strain.
# Thickness H = 0.02 m (y = -0.01 .. 0.01); the particles at x <= 0 are held, with a particle
# column on x = 0 and a clamp zone of 0.05 m behind it (PySPH clamps L/4 = 0.05 m); the last
# column lies at x = 0.2 m and the plate ends half a spacing beyond, so the free length from the
# clamp column is L = 0.2 m + dp/2 (0.201 m at dp = 0.002; the check reads it from the deck).
# The free part starts with the first Euler-Bernoulli cantilever mode as a vertical velocity,
#   v_y(x) = V_f c0 [M (cos kx - cosh kx) - N (sin kx - sinh kx)] / Q,   x > 0 (step(x)),
#   k = 1.875 / L = 9.375 1/m, M = sin kL + sinh kL, N = cos kL + cosh kL,
#   Q = 2 (cos kL sinh kL - sin kL cosh kL), c0 = sqrt(K / rho) = 57.0266 m/s,
# so the tip starts at V_f c0. V_f is the leading factor of the expression: the default
# V_f = 0.001 (tip velocity 0.057 m/s, amplitude ~ 2.3 mm = H / 9) is the small-amplitude period
# check; the paper's V_f = 0.05 (amplitude ~ 0.58 L linear estimate) is the stability run, e.g.
#   --set 'bodies.0.initial.velocity.1=0.05 * 57.0266 * (...same bracket...)'
# (tests/cases/oscillating_plate.cmake does this). Thin-plate (plane-strain Euler-Bernoulli)
# period: omega^2 = E H^2 k^4 / (12 rho (1 - nu^2)), T = 0.25658 s for L = 0.201 m (0.25403 s for
# the paper's 0.2 m, whose mode shape the initial velocity keeps).
title: oscillating cantilever plate, plane strain (Gray, Monaghan & Swift 2001)
dimension: 2
solver:
  end_time: 1.0                # 3.9 thin-plate periods: 6 tip zero crossings even at dp = 0.005
  integrator: leapfrog
  cfl: 0.3
output:
  snapshot_interval: 0.02
  probe_interval: 1.0e-4
bodies:
  - name: plate
    # The defaults of solids (h = 1.3 dp, quadratic gradient weights, hourglass 0.05): at
    # dp = 0.002 the period is 1.5 % above the continuum of the free length (cases/README.md).
    # The spacing must fit the plate box (0.252 x 0.02 at dp = 0.002: box / dp integer).
    spacing: 0.002             # H / 10 (SPHinXsys and PySPH resolution)
    kernel: wendland_c2
    material: {model: svk, density: 1000, young: 2.0e6, poisson: 0.3975}
    geometry:
      - box: {min: [-0.051, -0.01], max: [0.201, 0.01]}
    regions:
      clamp: {box: {min: [-1, -1], max: [0, 1]}}   # the column on x = 0 and the clamp zone
    constraints:
      - {region: clamp, fixed: [1, 1]}
    initial:
      velocity:
        - 0
        - "0.001 * 57.0266 * ((sin(1.875) + sinh(1.875)) * (cos(9.375 * x) - cosh(9.375 * x)) - (cos(1.875) + cosh(1.875)) * (sin(9.375 * x) - sinh(9.375 * x))) / (2 * (cos(1.875) * sinh(1.875) - sin(1.875) * cosh(1.875))) * step(x)"
probes:
  - {name: tip, type: point, body: plate, point: [0.2, 0], quantity: displacement}
  - {name: energy, type: energy, body: plate}
  - {name: bonds, type: bonds, body: plate}
