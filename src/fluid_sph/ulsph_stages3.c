/* SPDX-License-Identifier: MIT
 * fluid_sph/ulsph_stages3.c - the UL solid stage kernels for 3D. */
#define FSI_DIM 3
#define UL_FN(name) name##_3d
#include "fluid_sph/ulsph_stages.h"
