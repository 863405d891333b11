/* SPDX-License-Identifier: MIT */
#include "core/types.h"
typedef int fsi_tlsph_placeholder_;
