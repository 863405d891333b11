/* SPDX-License-Identifier: MIT
 * core/expr.c - thin wrapper over GNU libmatheval. */
#include "core/expr.h"

#include <matheval.h>
#include <string.h>

#include "core/mem.h"

struct fsi_expr {
    void *ev;
    bool uniform;
};

fsi_err fsi_expr_create(const char *text, fsi_expr **out)
{
    FSI_CHECK(text && out, FSI_ERR_ARG, "NULL argument");
    /* matheval's parser reads a writable copy */
    char *copy = fsi_malloc("expr", strlen(text) + 1, 1);
    FSI_CHECK(copy, FSI_ERR_MEM, "cannot allocate expression");
    memcpy(copy, text, strlen(text) + 1);
    void *ev = evaluator_create(copy);
    fsi_free(copy);
    FSI_CHECK(ev, FSI_ERR_CONFIG, "cannot parse expression '%s'", text);
    char **names;
    int count;
    evaluator_get_variables(ev, &names, &count);
    bool uniform = true;
    for (int k = 0; k < count; k++) {
        const char *v = names[k];
        if (strcmp(v, "x") && strcmp(v, "y") && strcmp(v, "z") && strcmp(v, "t")) {
            char bad[64];
            snprintf(bad, sizeof bad, "%s", v);
            evaluator_destroy(ev);
            FSI_CHECK(0, FSI_ERR_CONFIG,
                      "expression '%s': unknown variable '%s' (allowed: x, y, z, t)", text, bad);
        }
        if (strcmp(v, "t") != 0) {
            uniform = false;
        }
    }
    fsi_expr *e = fsi_malloc("expr", 1, sizeof(*e));
    if (!e) {
        evaluator_destroy(ev);
        FSI_CHECK(0, FSI_ERR_MEM, "cannot allocate expression");
    }
    e->ev = ev;
    e->uniform = uniform;
    *out = e;
    return FSI_OK;
}

void fsi_expr_destroy(fsi_expr **e)
{
    if (!e || !*e) {
        return;
    }
    evaluator_destroy((*e)->ev);
    fsi_free(*e);
    *e = NULL;
}

fsi_real fsi_expr_eval(const fsi_expr *e, fsi_real x, fsi_real y, fsi_real z, fsi_real t)
{
    char *names[] = {"x", "y", "z", "t"};
    double vals[] = {x, y, z, t};
    return evaluator_evaluate(e->ev, 4, names, vals);
}

bool fsi_expr_is_uniform(const fsi_expr *e)
{
    return e->uniform;
}
