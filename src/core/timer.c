/* SPDX-License-Identifier: MIT */
#include "core/types.h"
typedef int fsi_timer_placeholder_;
