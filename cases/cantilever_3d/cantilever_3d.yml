# 3D steel cantilever under large deflection (seed fig. 10): a 1.0 x 0.1 x 0.1 m beam clamped
# at x = 0 (the part x < 0, 0.075 m long, is held) is released with v_z = v0 (x/L)^2, v0 = 100 m/s: the tip swings
# to about 20% of the length. Eulerian-kernel SPH fractures numerically in this test; TLSPH must
# not (no bond beyond the 20% stretch used as a numerical-fracture detector) and the peak tip
# deflection must converge with refinement.
title: 3D cantilever, large deflection (seed fig. 10)
dimension: 3
solver:
  end_time: 4.0e-3
output:
  snapshot_interval: 2.0e-4
  probe_interval: 1.0e-5
bodies:
  - name: beam
    spacing: 0.0125
    material: {model: svk, density: 7800, young: 2.0e11, poisson: 0.3}
    fracture: {critical_stretch: 0.2}    # detector only: a healthy run never gets near it
    geometry:
      - box: {min: [-0.075, 0, 0], max: [1.0, 0.1, 0.1]}
    regions:
      clamp: {box: {min: [-1, -1, -1], max: [0, 1, 1]}}
    constraints:
      - {region: clamp, fixed: true}
    initial:
      velocity: ["0", "0", "100 * (x / 1.0)^2 * step(x)"]
probes:
  - {name: tip, type: point, body: beam, point: [1.0, 0.05, 0.05], quantity: displacement}
  - {name: bonds, type: bonds, body: beam}
  - {name: energy, type: energy, body: beam}
