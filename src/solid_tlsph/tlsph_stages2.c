/* SPDX-License-Identifier: MIT
 * solid_tlsph/tlsph_stages2.c - the stage kernels for 2D (plane strain). */
#define FSI_DIM 2
#define TL_FN(name) name##_2d
#include "solid_tlsph/tlsph_stages.h"
