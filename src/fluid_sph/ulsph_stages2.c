/* SPDX-License-Identifier: MIT
 * fluid_sph/ulsph_stages2.c - the UL solid stage kernels for 2D (plane strain). */
#define FSI_DIM 2
#define UL_FN(name) name##_2d
#include "fluid_sph/ulsph_stages.h"
