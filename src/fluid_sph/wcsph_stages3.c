/* SPDX-License-Identifier: MIT
 * fluid_sph/wcsph_stages3.c - the WCSPH stage kernels for 3D, once per kernel kind. */
#define FSI_DIM 3

#define WC_KER FSI_KERNEL_CUBIC
#define WC_FN(name) name##_3d_cubic
#include "fluid_sph/wcsph_stages.h"
#undef WC_FN
#undef WC_KER

#define WC_KER FSI_KERNEL_WENDLAND_C2
#define WC_FN(name) name##_3d_wc2
#include "fluid_sph/wcsph_stages.h"
#undef WC_FN
#undef WC_KER
