/* SPDX-License-Identifier: MIT
 * core/expr.h - scalar expressions of x, y, z, t (muparser), for initial velocity fields, load
 * ramps and prescribed motions given in the deck as strings. The functions, constants and
 * operators are listed in docs/deck.md. An fsi_expr holds its variables: one must not be
 * evaluated by two threads at once (none is: the deck and the driver evaluate on one thread). */
#ifndef FSI_EXPR_H
#define FSI_EXPR_H
#include "core/err.h"
#include "core/types.h"

typedef struct fsi_expr fsi_expr;

/** Compile @p text; only the variables x, y, z, t are allowed. FSI_ERR_CONFIG on a syntax error
 *  (the message gives muparser's reason and position), an unknown variable or function (the
 *  message names it), an assignment or several comma-separated values. */
fsi_err fsi_expr_create(const char *text, fsi_expr **out);
void fsi_expr_destroy(fsi_expr **e);
/** Value at (x, y, z, t). */
fsi_real fsi_expr_eval(const fsi_expr *e, fsi_real x, fsi_real y, fsi_real z, fsi_real t);
/** True if the expression does not depend on x, y or z. */
bool fsi_expr_is_uniform(const fsi_expr *e);

#endif /* FSI_EXPR_H */
