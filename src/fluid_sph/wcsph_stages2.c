/* SPDX-License-Identifier: MIT
 * fluid_sph/wcsph_stages2.c - the WCSPH stage kernels for 2D. */
#define FSI_DIM 2
#define WC_FN(name) name##_2d
#include "fluid_sph/wcsph_stages.h"
