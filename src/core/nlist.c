/* SPDX-License-Identifier: MIT */
#include "core/types.h"
typedef int fsi_nlist_placeholder_;
