/* SPDX-License-Identifier: MIT
 * fluid_sph/wcsph_stages3.c - the WCSPH stage kernels for 3D. */
#define FSI_DIM 3
#define WC_FN(name) name##_3d
#include "fluid_sph/wcsph_stages.h"
