/* SPDX-License-Identifier: MIT
 * solid_ulsph/ulsph_stages3.c - the UL solid stage kernels for 3D. */
#define FSI_DIM 3
#define UL_FN(name) name##_3d
#include "solid_ulsph/ulsph_stages.h"
