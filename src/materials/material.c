/* SPDX-License-Identifier: MIT */
#include "materials/material.h"
typedef int fsi_mat_placeholder_;
