/* SPDX-License-Identifier: MIT */
#include "core/types.h"
typedef int fsi_geometry_placeholder_;
