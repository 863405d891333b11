# Oscillating cantilever plate (Gray, Monaghan & Swift 2001; cases/README.md oscillating_plate).
#
# oscillating_plate_period: the deck as it is (dp = H/10 = 0.002, h = 0.8 dp, V_f = 0.001): T
# within 3 % of thin-plate theory, 3rd tip peak >= 95 % of the 1st. It runs at FULL resolution
# because no cheaper one meets 3 % honestly (h = 0.8 dp: dp = 0.0025 gives +3.5 %, 0.004 +6.5 %,
# 0.005 +8.1 %; measured +2.7 % at 0.002). About 38 s in Release on 2 cores; label slow (Release
# pass only): under the sanitizers it took 224 s, the longest test of that pass, and
# oscillating_plate_stability_vf005 below runs the same TLSPH code there.
fsi_add_case_test(oscillating_plate_period
  DECK cases/oscillating_plate/oscillating_plate.yml CHECK check_oscillating_plate.py
  SET output.snapshot_interval=0
  ARGS --mode period
  LABELS slow
  TIMEOUT 600)

# oscillating_plate_stability_vf005: the paper's large amplitude V_f = 0.05 (tip ~ 0.55 L) at
# reduced resolution dp = 0.0025 (8 particles thick): no broken bond (critical stretch 0.5),
# bounded finite tip, |E_total(t) - E_total(0)| <= 1e-3 E_kinetic(0) over 1 s (measured 7.5e-5).
set(_plate_vf005 "0.05 * 57.0266 * ((sin(1.875) + sinh(1.875)) * (cos(9.375 * x) - cosh(9.375 * x)) - (cos(1.875) + cosh(1.875)) * (sin(9.375 * x) - sinh(9.375 * x))) / (2 * (cos(1.875) * sinh(1.875) - sin(1.875) * cosh(1.875))) * step(x)")
fsi_add_case_test(oscillating_plate_stability_vf005
  DECK cases/oscillating_plate/oscillating_plate.yml CHECK check_oscillating_plate.py
  SET output.snapshot_interval=0 bodies.0.spacing=0.0025
      "bodies.0.geometry.0.box.min=[-0.05125,-0.01]" "bodies.0.geometry.0.box.max=[0.20125,0.01]"
      "bodies.0.initial.velocity.1=${_plate_vf005}"
  ARGS --mode stability --energy-tol 1e-3
  TIMEOUT 600)
