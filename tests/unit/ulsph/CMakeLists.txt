# SPDX-License-Identifier: MIT
# The classic updated-Lagrangian SPH solid (fluid_sph/ulsph.h).
fsi_add_unit_test(test_ulsph SOURCES test_ulsph.c LIBS fsi_fluid_sph)
