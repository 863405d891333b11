/* SPDX-License-Identifier: MIT
 * core/expr.h - scalar expressions of x, y, z, t (GNU libmatheval), for initial velocity fields,
 * load ramps and prescribed motions given in the deck as strings. */
#ifndef FSI_EXPR_H
#define FSI_EXPR_H
#include "core/err.h"
#include "core/types.h"

typedef struct fsi_expr fsi_expr;

/** Compile @p text; only the variables x, y, z, t are allowed. FSI_ERR_CONFIG on a syntax error
 *  or an unknown variable (the message names it). */
fsi_err fsi_expr_create(const char *text, fsi_expr **out);
void fsi_expr_destroy(fsi_expr **e);
/** Value at (x, y, z, t). */
fsi_real fsi_expr_eval(const fsi_expr *e, fsi_real x, fsi_real y, fsi_real z, fsi_real t);
/** True if the expression does not depend on x, y or z. */
bool fsi_expr_is_uniform(const fsi_expr *e);

#endif /* FSI_EXPR_H */
