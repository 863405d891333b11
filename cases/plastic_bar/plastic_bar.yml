# A steel bar pulled slowly beyond yield (J2 plasticity with linear isotropic hardening). The
# x = 0 layer slides on a roller, the x = L layer moves at 0.5 m/s (ramped in over 0.2 ms); after
# 2.4 ms the mid-length strain is about 1%, eight times the yield strain. Reference: uniaxial
# stress with linear hardening, sigma = sigma_y + H alpha, eps = sigma / E + alpha.
title: J2 bar in uniaxial tension
dimension: 3
solver:
  end_time: 2.4e-3
output:
  snapshot_interval: 0
  probe_interval: 1.0e-5
bodies:
  - name: bar
    spacing: 0.005
    material: {model: j2, density: 7800, young: 2.0e11, poisson: 0.3, yield: 2.5e8, hardening: 2.0e9}
    viscosity: {alpha: 0.2, beta: 0}
    geometry:
      - box: {min: [0, 0, 0], max: [0.1, 0.02, 0.02]}
    regions:
      roller: {box: {min: [-1, -1, -1], max: [0.005, 1, 1]}}
      pulled: {box: {min: [0.095, -1, -1], max: [1, 1, 1]}}
    constraints:
      - {region: roller, fixed: [1, 0, 0]}
      - {region: pulled, velocity: ["0.5 * (1 - exp(-t / 2e-4))", "0", "0"]}
probes:
  - {name: a, type: point, body: bar, point: [0.0275, 0.0075, 0.0075], quantity: displacement}
  - {name: b, type: point, body: bar, point: [0.0725, 0.0075, 0.0075], quantity: displacement}
  - {name: mid, type: stress, body: bar, point: [0.0525, 0.0075, 0.0075]}
