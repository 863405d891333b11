/* SPDX-License-Identifier: MIT
 * solid_tlsph/tlsph_stages3.c - the stage kernels for 3D. */
#define FSI_DIM 3
#define TL_FN(name) name##_3d
#include "solid_tlsph/tlsph_stages.h"
