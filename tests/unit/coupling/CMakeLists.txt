# SPDX-License-Identifier: MIT
# Fluid-structure coupling (coupling/coupling.h) with the WCSPH fluid.
fsi_add_unit_test(test_coupling SOURCES test_coupling.c LIBS fsi_coupling fsi_fluid_sph)
