# One perturbed particle in a steel strip under 3 GPa initial tension (seed fig. 11;
# Swegle, Hicks & Attaway 1995). Both ends are held; the initial second Piola-Kirchhoff stress
# S_xx = 3 GPa is in equilibrium. One particle near the middle is displaced by 1% of the
# spacing across the strip. Eulerian-kernel SPH is unstable in tension (Swegle): the
# perturbation grows. In TLSPH the kernel lives in the reference configuration and the
# perturbation radiates away: its local amplitude decays.
title: perturbed particle under initial tension (seed fig. 11)
dimension: 2
solver:
  end_time: 1.0e-3             # ~12 transits L/c of the 0.5 m strip
output:
  snapshot_interval: 1.0e-4
  probe_interval: 1.0e-6
bodies:
  - name: strip
    spacing: 0.005
    material: {model: svk, density: 7800, young: 2.0e11, poisson: 0.3}
    geometry:
      - box: {min: [0, 0], max: [0.5, 0.05]}
    regions:
      ends: {box: {min: [-1, -1], max: [0.0101, 1]}}
      far: {box: {min: [0.4899, -1], max: [1, 1]}}
      kicked: {sphere: {center: [0.2525, 0.0275], radius: 0.001}}
    constraints:
      - {region: ends, fixed: [1, 1]}
      - {region: far, fixed: [1, 1]}
    initial:
      stress: [3.0e9, 0, 0, 0, 0, 0]
      perturb: {region: kicked, displacement: [0, 5.0e-5]}
probes:
  - {name: kicked, type: point, body: strip, point: [0.2525, 0.0275], quantity: displacement}
  - {name: neighbour, type: point, body: strip, point: [0.2575, 0.0275], quantity: displacement}
  - {name: energy, type: energy, body: strip}
