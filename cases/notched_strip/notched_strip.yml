# A notched strip pulled apart: the ends move outwards at 1 m/s (ramped in over 0.2 ms); a
# bond breaks when its stretch exceeds 1%. The crack must start at the notch and run across the
# strip there; the broken bonds are counted in a probe and the damage field is in the
# snapshots.
title: notched strip pulled apart, fracture by bond breaking
dimension: 2
solver:
  end_time: 3.0e-3
output:
  snapshot_interval: 5.0e-5
  probe_interval: 1.0e-5
bodies:
  - name: strip
    spacing: 0.002
    material: {model: svk, density: 1200, young: 3.0e9, poisson: 0.35}
    viscosity: {alpha: 2.0, beta: 0.0}   # damps the release wave at the crack tip (0.5 fragments the strip)
    fracture: {critical_stretch: 0.01}
    geometry:
      - box: {min: [0, 0], max: [0.2, 0.04]}
      - box: {min: [0.0985, 0.0295], max: [0.1015, 0.05]}
        subtract: true
    regions:
      left: {box: {min: [-1, -1], max: [0.006, 1]}}
      right: {box: {min: [0.194, -1], max: [1, 1]}}
    constraints:
      - {region: left, velocity: ["-1 * (1 - exp(-t / 2e-4))", "0"]}
      - {region: right, velocity: ["1 * (1 - exp(-t / 2e-4))", "0"]}
probes:
  - {name: bonds, type: bonds, body: strip}
  - {name: reaction, type: reaction, body: strip, region: right}
  - {name: energy, type: energy, body: strip}
