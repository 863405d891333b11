/* SPDX-License-Identifier: MIT
 * solid_ulsph/ulsph_stages2.c - the UL solid stage kernels for 2D (plane strain). */
#define FSI_DIM 2
#define UL_FN(name) name##_2d
#include "solid_ulsph/ulsph_stages.h"
