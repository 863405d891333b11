# SPDX-License-Identifier: MIT
# The classic updated-Lagrangian SPH solid (solid_ulsph/ulsph.h).
fsi_add_unit_test(test_ulsph SOURCES test_ulsph.c LIBS fsi_solid_ulsph)
