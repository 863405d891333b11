/* SPDX-License-Identifier: MIT
 * io/params_set.c - command-line overrides "a.b.c=value" (fsi_params_set): the key path
 * walked (and created) through mappings and sequences, the value parsed as YAML. */
#include <ctype.h>
#include <limits.h>
#include <string.h>

#include "core/mem.h"
#include "io/params_impl.h"

/* Nodes made by --set carry this file name; their line is the ordinal of the assignment. */
static const char set_file[] = "--set";

struct setpath {
    const char *a;                          /* the assignment */
    int nseg;                               /* key segments */
    int off[PARAMS_MAX_SEGS];               /* offset of each segment in a */
    char seg[PARAMS_MAX_SEGS][PARAMS_PATH]; /* NUL-terminated copies */
};

static int seg_index(const char *s, int *idx)
{
    if (!s[0]) {
        return 0;
    }
    long v = 0;
    for (const char *c = s; *c; c++) {
        if (!isdigit((unsigned char)*c) || v > INT_MAX / 10) {
            return 0;
        }
        v = 10 * v + (*c - '0');
    }
    if (v > INT_MAX) {
        return 0;
    }
    *idx = (int)v;
    return 1;
}

/* One step of a --set path from container @p cur by segment @p i: *next is the existing node
 * (NULL when absent; created as a mapping if @p create and i is not the last segment). */
static fsi_err set_step(struct setpath *sp, fsi_pnode *cur, int i, int create, int line,
                        fsi_pnode **next)
{
    const char *s = sp->seg[i];
    const int last = i == sp->nseg - 1;
    *next = NULL;
    if (cur->kind == PN_SCALAR) {
        FSI_CHECK(0, FSI_ERR_CONFIG, "--set %s: '%s' is a scalar, it has no key '%s'", sp->a,
                  cur->path, s);
    }
    fsi_pnode *c = NULL;
    if (cur->kind == PN_MAP) {
        c = prm_find_key(cur, s);
    } else {
        int idx = 0;
        FSI_CHECK(seg_index(s, &idx), FSI_ERR_CONFIG,
                  "--set %s: '%s' is a sequence; '%s' is not an index", sp->a, cur->path, s);
        FSI_CHECK(idx <= cur->n, FSI_ERR_CONFIG,
                  "--set %s: index %d is out of range, '%s' has %d elements", sp->a, idx, cur->path,
                  cur->n);
        c = idx < cur->n ? cur->child[idx] : NULL;
    }
    if (!c && create && !last) {
        c = prm_node_add(cur, cur->kind == PN_MAP ? s : NULL, set_file, line, sp->off[i] + 1);
        FSI_CHECK(c, FSI_ERR_MEM, "cannot allocate deck node");
        c->kind = PN_MAP;
    }
    *next = c;
    return FSI_OK;
}

/* Walk segments 0..nseg-2 from the root: *parent is the container of the last segment (NULL if
 * it does not exist yet and !create). */
static fsi_err set_walk(struct setpath *sp, fsi_params *p, int create, int line, fsi_pnode **parent)
{
    fsi_pnode *cur = p->root;
    for (int i = 0; i < sp->nseg - 1 && cur; i++) {
        FSI_CALL(set_step(sp, cur, i, create, line, &cur));
    }
    if (cur) {
        fsi_pnode *dummy;
        FSI_CALL(set_step(sp, cur, sp->nseg - 1, 0, line, &dummy)); /* validate the last */
    }
    *parent = cur;
    return FSI_OK;
}

fsi_err fsi_params_set(fsi_params *p, const char *assignment)
{
    FSI_CHECK(p && assignment, FSI_ERR_ARG, "fsi_params_set: NULL argument");
    const int line = ++p->nset; /* the ordinal counts failed assignments too */
    const char *a = assignment;
    const char *eq = strchr(a, '=');
    FSI_CHECK(eq, FSI_ERR_CONFIG, "--set %s: expected key.path=value", a);
    FSI_CHECK(eq != a, FSI_ERR_CONFIG, "--set %s: empty key", a);
    const char *val = eq + 1;
    FSI_CHECK(val[strspn(val, " \t")] != '\0', FSI_ERR_CONFIG, "--set %s: empty value", a);

    struct setpath *sp = fsi_malloc("params", 1, sizeof(*sp));
    FSI_CHECK(sp, FSI_ERR_MEM, "cannot allocate --set path");
    sp->a = a;
    fsi_err e = FSI_OK;
    for (const char *s = a; s <= eq;) {
        const char *end = s;
        while (end < eq && *end != '.') {
            end++;
        }
        FSI_CHECK_GOTO(sp->nseg < PARAMS_MAX_SEGS, e, FSI_ERR_CONFIG, out_free_path,
                       "--set %s: more than %d key segments", a, PARAMS_MAX_SEGS);
        const int seglen = (int)(end - s);
        FSI_CHECK_GOTO(seglen > 0 && seglen < PARAMS_PATH, e, FSI_ERR_CONFIG, out_free_path,
                       "--set %s: %s key segment at column %d", a, seglen ? "too long" : "empty",
                       (int)(s - a) + 1);
        sp->off[sp->nseg] = (int)(s - a);
        memcpy(sp->seg[sp->nseg], s, (size_t)seglen);
        sp->seg[sp->nseg][seglen] = '\0';
        sp->nseg++;
        s = end + 1;
    }

    fsi_pnode *parent = NULL;
    FSI_CALL_GOTO(set_walk(sp, p, 0, line, &parent), e, out_free_path); /* validate only */

    fsi_pnode *tmp = prm_node_add(NULL, NULL, set_file, line, (int)(val - a) + 1);
    FSI_CHECK_GOTO(tmp, e, FSI_ERR_MEM, out_free_path, "cannot allocate --set value");
    struct prm_builder b = {.file = set_file,
                            .text = val,
                            .len = strlen(val),
                            .assign = a,
                            .line0 = line,
                            .col0 = (int)(val - a)};
    int empty = 0;
    FSI_CALL_GOTO(prm_parse_into(&b, tmp, &empty), e, out_free_tmp);
    FSI_CHECK_GOTO(!empty, e, FSI_ERR_CONFIG, out_free_tmp, "--set %s: empty value", a);
    FSI_CHECK_GOTO(tmp->kind == PN_SCALAR || !b.block_root, e, FSI_ERR_CONFIG, out_free_tmp,
                   "--set %s: the value must be a scalar or a flow collection ([...] or {...}); "
                   "quote it to pass text containing ': '",
                   a);

    FSI_CALL_GOTO(set_walk(sp, p, 1, line, &parent), e, out_free_tmp); /* create */
    FSI_CHECK_GOTO(parent, e, FSI_ERR_INTERNAL, out_free_tmp, "--set %s: no parent", a);
    const char *last = sp->seg[sp->nseg - 1];
    fsi_pnode *dst = NULL;
    if (parent->kind == PN_MAP) {
        dst = prm_find_key(parent, last);
    } else {
        int idx = 0;
        seg_index(last, &idx);
        dst = idx < parent->n ? parent->child[idx] : NULL;
    }
    if (!dst) {
        dst = prm_node_add(parent, parent->kind == PN_MAP ? last : NULL, set_file, line,
                           sp->off[sp->nseg - 1] + 1);
        FSI_CHECK_GOTO(dst, e, FSI_ERR_MEM, out_free_tmp, "cannot allocate deck node");
    }
    e = prm_node_move(dst, tmp); /* frees tmp */
    fsi_free(sp);
    FSI_CALL(e);
    return FSI_OK;

out_free_tmp:
    prm_node_free(tmp);
out_free_path:
    fsi_free(sp);
    return e;
}
