# SPDX-License-Identifier: MIT
# The TLSPH solid (solid_tlsph/tlsph.h): one program, one file per topic (test_tlsph.c lists
# them and holds main; tlsph_test.h the shared bodies and helpers).
fsi_add_unit_test(test_tlsph
  SOURCES test_tlsph.c tlsph_test.c test_tlsph_gradient.c test_tlsph_stress.c
          test_tlsph_forces.c test_tlsph_fracture.c test_tlsph_stress_points.c test_tlsph_model.c
  LIBS fsi_solid_tlsph)
