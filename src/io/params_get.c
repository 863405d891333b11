/* SPDX-License-Identifier: MIT
 * io/params_get.c - typed getters: scalar conversion (numbers, integers, booleans, names,
 * vectors), lookups that mark keys used, defaults inserted into the tree, and
 * fsi_params_require. */
#include <ctype.h>
#include <errno.h>
#include <limits.h>
#include <math.h>
#include <stdarg.h>
#include <stdbool.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>

#include "core/mem.h"
#include "io/params_impl.h"

/* --- scalar conversion --------------------------------------------------------------------- */

/* Equal ignoring ASCII letter case. */
static int ieq(const char *a, const char *b)
{
    for (; *a && *b; a++, b++) {
        if (tolower((unsigned char)*a) != tolower((unsigned char)*b)) {
            return 0;
        }
    }
    return *a == *b;
}

static fsi_err want_kind(const fsi_pnode *n, enum pkind kind, const char *what)
{
    if (n->kind != kind) {
        char l[PARAMS_PATH], d[PARAMS_DESC];
        return NERR(n, "%s: expected %s, got %s", prm_label(n, l, sizeof l), what,
                    prm_describe(n, d, sizeof d));
    }
    return FSI_OK;
}

/* strtod over the whole string; 0 if it is not a number. */
static int parse_double(const char *s, double *v)
{
    if (!s || !s[0] || isspace((unsigned char)s[0])) {
        return 0;
    }
    char *end;
    errno = 0;
    *v = strtod(s, &end);
    return end != s && *end == '\0';
}

/* YAML's spelling of the non-finite numbers: [-+].inf, .nan in any case. */
static int yaml_nonfinite(const char *s)
{
    if (*s == '+' || *s == '-') {
        s++;
    }
    return ieq(s, ".inf") || ieq(s, ".nan");
}

static fsi_err conv_real(const fsi_pnode *n, double *v)
{
    FSI_CALL(want_kind(n, PN_SCALAR, "a number"));
    char l[PARAMS_PATH], d[PARAMS_DESC];
    double x;
    const int ok = parse_double(n->value, &x);
    if (yaml_nonfinite(n->value) || (ok && !isfinite(x))) {
        return NERR(n, "%s: must be finite, got %s", prm_label(n, l, sizeof l),
                    prm_describe(n, d, sizeof d));
    }
    if (!ok) {
        return NERR(n, "%s: expected a number, got %s", prm_label(n, l, sizeof l),
                    prm_describe(n, d, sizeof d));
    }
    *v = x;
    return FSI_OK;
}

static fsi_err conv_int(const fsi_pnode *n, int *v)
{
    FSI_CALL(want_kind(n, PN_SCALAR, "an integer"));
    char l[PARAMS_PATH], d[PARAMS_DESC];
    const char *s = n->value;
    if (s[0] && !isspace((unsigned char)s[0])) {
        char *end;
        errno = 0;
        const long long x = strtoll(s, &end, 10);
        if (end != s && *end == '\0') {
            if (errno == ERANGE || x < INT_MIN || x > INT_MAX) {
                return NERR(n, "%s: integer out of range, got %s", prm_label(n, l, sizeof l),
                            prm_describe(n, d, sizeof d));
            }
            *v = (int)x;
            return FSI_OK;
        }
    }
    double r; /* 1e6, 2.0: a real with an integral value */
    if (parse_double(s, &r) && isfinite(r)) {
        if (r < INT_MIN || r > INT_MAX) {
            return NERR(n, "%s: integer out of range, got %s", prm_label(n, l, sizeof l),
                        prm_describe(n, d, sizeof d));
        }
        if ((double)(int)r == r) {
            *v = (int)r;
            return FSI_OK;
        }
    }
    return NERR(n, "%s: expected an integer, got %s", prm_label(n, l, sizeof l),
                prm_describe(n, d, sizeof d));
}

static fsi_err conv_bool(const fsi_pnode *n, bool *v)
{
    static const char *const yes[] = {"true", "yes", "on"}, *const no[] = {"false", "no", "off"};
    FSI_CALL(want_kind(n, PN_SCALAR, "a boolean"));
    for (int k = 0; k < 3; k++) {
        if (ieq(n->value, yes[k]) || ieq(n->value, no[k])) {
            *v = ieq(n->value, yes[k]);
            return FSI_OK;
        }
    }
    char l[PARAMS_PATH], d[PARAMS_DESC];
    return NERR(n, "%s: expected a boolean (true/false, yes/no, on/off), got %s",
                prm_label(n, l, sizeof l), prm_describe(n, d, sizeof d));
}

static fsi_err conv_enum(const fsi_pnode *n, const char *const *names, int count, int *v)
{
    FSI_CALL(want_kind(n, PN_SCALAR, "a name"));
    for (int k = 0; k < count; k++) {
        if (strcmp(n->value, names[k]) == 0) {
            *v = k;
            return FSI_OK;
        }
    }
    char list[PARAMS_MSG / 2] = "", l[PARAMS_PATH], d[PARAMS_DESC];
    size_t len = 0;
    for (int k = 0; k < count && len < sizeof list; k++) {
        const int w = snprintf(list + len, sizeof list - len, "%s'%s'", k ? ", " : "", names[k]);
        len += w > 0 ? (size_t)w : 0;
    }
    int bestd = INT_MAX;
    const char *best = prm_closest(n->value, names, count, NULL, &bestd);
    return NERR(n, "%s: unknown value %s (allowed: %s)%s%s%s", prm_label(n, l, sizeof l),
                prm_describe(n, d, sizeof d), list, best ? "; did you mean '" : "",
                best ? best : "", best ? "'?" : "");
}

static fsi_err conv_reals(const fsi_pnode *n, int nmin, int nmax, double *v, int *count)
{
    char l[PARAMS_PATH], what[64];
    if (nmin == nmax) {
        snprintf(what, sizeof what, "a sequence of %d numbers", nmin);
    } else {
        snprintf(what, sizeof what, "a sequence of at most %d numbers", nmax);
    }
    FSI_CALL(want_kind(n, PN_SEQ, what));
    if (n->n < nmin || n->n > nmax) {
        return NERR(n, "%s: expected %s%d numbers, got %d", prm_label(n, l, sizeof l),
                    nmin == nmax ? "" : "at most ", nmax, n->n);
    }
    for (int i = 0; i < n->n; i++) {
        FSI_CALL(conv_real(n->child[i], &v[i]));
    }
    *count = n->n;
    return FSI_OK;
}

/* --- lookup and defaults ------------------------------------------------------------------- */

/* Find @p key in mapping @p map and mark it used; *out = NULL when absent. */
static fsi_err lookup(const fsi_params *p, const fsi_pnode *map, const char *key,
                      const fsi_pnode **out)
{
    FSI_CHECK(p && map && key, FSI_ERR_ARG, "NULL deck, mapping or key (key '%s')",
              key ? key : "(null)");
    *out = NULL;
    if (map->kind != PN_MAP) {
        char l[PARAMS_PATH], d[PARAMS_DESC];
        return NERR(map, "%s: expected a mapping (holding '%s'), got %s",
                    prm_label(map, l, sizeof l), key, prm_describe(map, d, sizeof d));
    }
    *out = fsi_pnode_child(map, key);
    if (*out && (*out)->refuted) { /* a typo stand-in read as itself: see need() */
        return NERR(*out, "key '%s' was read for the missing '%s'", (*out)->path,
                    (*out)->taken_for);
    }
    return FSI_OK;
}

/* A required key: a missing one is an error - unless an unread entry of the mapping is close to
 * it (the did-you-mean rule of the unknown-key check). Whether that entry is a misspelling or a
 * key the application reads later, only the rest of the reading can tell, and a missing key
 * stops it; so the entry stands in for the key (the value the user most likely meant) and the
 * reading goes on. The deck fails all the same: fsi_params_check_unused, once every key has been
 * asked for, reports the entry as the unknown key it is, with the did-you-mean of the missing
 * key; if instead the entry is read under its own name (it was no typo), that read fails with
 * the missing key. Any other deck error meanwhile reports the missing key too (prm_nerr), as the
 * reading would have without the stand-in. */
static fsi_err need(const fsi_params *p, const fsi_pnode *map, const char *key, const char *what,
                    const fsi_pnode **out)
{
    FSI_CALL(lookup(p, map, key, out));
    if (*out) {
        return FSI_OK;
    }
    fsi_pnode *t = prm_typo_of(map, key);
    if (!t) {
        return prm_missing(__FILE__, __LINE__, __func__, map, key, what);
    }
    t->taken_for = prm_dup(key);
    t->taken_what = prm_dup(what);
    if (!t->taken_for || !t->taken_what) {
        fsi_free(t->taken_for);
        fsi_free(t->taken_what);
        t->taken_for = t->taken_what = NULL;
        FSI_CHECK(0, FSI_ERR_MEM, "cannot allocate the deck's typo record");
    }
    t->taken_seq = ++((fsi_params *)p)->ntaken; /* bookkeeping, as the used flags */
    *out = t;
    return FSI_OK;
}

/* Insert an absent key into @p map as a used node located at the mapping. */
static fsi_err insert(const fsi_pnode *map, const char *key, enum pkind kind, const char *text,
                      fsi_pnode **out)
{
    fsi_pnode *m = (fsi_pnode *)map;
    fsi_pnode *c = prm_node_add(m, key, m->file, m->line, m->col);
    FSI_CHECK(c, FSI_ERR_MEM, "cannot allocate deck default");
    c->kind = kind;
    c->used = 1;
    if (text) {
        c->value = prm_dup(text);
        FSI_CHECK(c->value, FSI_ERR_MEM, "cannot allocate deck default");
    }
    if (out) {
        *out = c;
    }
    return FSI_OK;
}

static void fmt_real(char *buf, size_t sz, double v)
{
    snprintf(buf, sz, "%.15g", v);
    if (strtod(buf, NULL) != v) {
        snprintf(buf, sz, "%.17g", v);
    }
}

/* Optional scalar: when absent, insert @p deftext (unless NULL); *out = NULL. */
static fsi_err opt_scalar(fsi_params *p, const fsi_pnode *map, const char *key, const char *deftext,
                          const fsi_pnode **out)
{
    FSI_CALL(lookup(p, map, key, out));
    if (!*out && deftext) {
        FSI_CALL(insert(map, key, PN_SCALAR, deftext, NULL));
    }
    return FSI_OK;
}

static fsi_err insert_reals(const fsi_pnode *map, const char *key, int n, const double *def)
{
    fsi_pnode *s;
    FSI_CALL(insert(map, key, PN_SEQ, NULL, &s));
    for (int i = 0; i < n; i++) {
        char buf[32];
        fmt_real(buf, sizeof buf, def[i]);
        FSI_CALL(insert(s, NULL, PN_SCALAR, buf, NULL));
    }
    return FSI_OK;
}

/* --- typed getters ------------------------------------------------------------------------- */

fsi_err fsi_params_real(const fsi_params *p, const fsi_pnode *map, const char *key, double *v)
{
    FSI_CHECK(v, FSI_ERR_ARG, "NULL output for key '%s'", key ? key : "(null)");
    const fsi_pnode *n;
    FSI_CALL(need(p, map, key, "a number", &n));
    FSI_CALL(conv_real(n, v));
    return FSI_OK;
}

fsi_err fsi_params_real_opt(fsi_params *p, const fsi_pnode *map, const char *key, double def,
                            double *v)
{
    FSI_CHECK(v, FSI_ERR_ARG, "NULL output for key '%s'", key ? key : "(null)");
    char buf[32];
    fmt_real(buf, sizeof buf, def);
    const fsi_pnode *n;
    FSI_CALL(opt_scalar(p, map, key, isfinite(def) ? buf : NULL, &n));
    *v = def;
    if (n) {
        FSI_CALL(conv_real(n, v));
    }
    return FSI_OK;
}

fsi_err fsi_params_int(const fsi_params *p, const fsi_pnode *map, const char *key, int *v)
{
    FSI_CHECK(v, FSI_ERR_ARG, "NULL output for key '%s'", key ? key : "(null)");
    const fsi_pnode *n;
    FSI_CALL(need(p, map, key, "an integer", &n));
    FSI_CALL(conv_int(n, v));
    return FSI_OK;
}

fsi_err fsi_params_int_opt(fsi_params *p, const fsi_pnode *map, const char *key, int def, int *v)
{
    FSI_CHECK(v, FSI_ERR_ARG, "NULL output for key '%s'", key ? key : "(null)");
    char buf[16];
    snprintf(buf, sizeof buf, "%d", def);
    const fsi_pnode *n;
    FSI_CALL(opt_scalar(p, map, key, buf, &n));
    *v = def;
    if (n) {
        FSI_CALL(conv_int(n, v));
    }
    return FSI_OK;
}

fsi_err fsi_params_bool(const fsi_params *p, const fsi_pnode *map, const char *key, bool *v)
{
    FSI_CHECK(v, FSI_ERR_ARG, "NULL output for key '%s'", key ? key : "(null)");
    const fsi_pnode *n;
    FSI_CALL(need(p, map, key, "a boolean", &n));
    FSI_CALL(conv_bool(n, v));
    return FSI_OK;
}

fsi_err fsi_params_bool_opt(fsi_params *p, const fsi_pnode *map, const char *key, bool def, bool *v)
{
    FSI_CHECK(v, FSI_ERR_ARG, "NULL output for key '%s'", key ? key : "(null)");
    const fsi_pnode *n;
    FSI_CALL(opt_scalar(p, map, key, def ? "true" : "false", &n));
    *v = def;
    if (n) {
        FSI_CALL(conv_bool(n, v));
    }
    return FSI_OK;
}

fsi_err fsi_params_string(const fsi_params *p, const fsi_pnode *map, const char *key,
                          const char **v)
{
    FSI_CHECK(v, FSI_ERR_ARG, "NULL output for key '%s'", key ? key : "(null)");
    const fsi_pnode *n;
    FSI_CALL(need(p, map, key, "a string", &n));
    FSI_CALL(want_kind(n, PN_SCALAR, "a string"));
    *v = n->value;
    return FSI_OK;
}

fsi_err fsi_params_string_opt(fsi_params *p, const fsi_pnode *map, const char *key, const char *def,
                              const char **v)
{
    FSI_CHECK(v, FSI_ERR_ARG, "NULL output for key '%s'", key ? key : "(null)");
    const fsi_pnode *n;
    FSI_CALL(lookup(p, map, key, &n));
    if (!n && def) { /* return the tree's copy so the pointer lives as long as p */
        fsi_pnode *c;
        FSI_CALL(insert(map, key, PN_SCALAR, def, &c));
        n = c;
    }
    *v = def;
    if (n) {
        FSI_CALL(want_kind(n, PN_SCALAR, "a string"));
        *v = n->value;
    }
    return FSI_OK;
}

fsi_err fsi_params_enum(const fsi_params *p, const fsi_pnode *map, const char *key,
                        const char *const *names, int n, int *v)
{
    FSI_CHECK(v && names && n > 0, FSI_ERR_ARG, "bad enum arguments for key '%s'",
              key ? key : "(null)");
    const fsi_pnode *node;
    FSI_CALL(need(p, map, key, "a name", &node));
    FSI_CALL(conv_enum(node, names, n, v));
    return FSI_OK;
}

fsi_err fsi_params_enum_opt(fsi_params *p, const fsi_pnode *map, const char *key,
                            const char *const *names, int n, int def, int *v)
{
    FSI_CHECK(v && names && n > 0 && def >= 0 && def < n, FSI_ERR_ARG,
              "bad enum arguments for key '%s'", key ? key : "(null)");
    const fsi_pnode *node;
    FSI_CALL(opt_scalar(p, map, key, names[def], &node));
    *v = def;
    if (node) {
        FSI_CALL(conv_enum(node, names, n, v));
    }
    return FSI_OK;
}

fsi_err fsi_params_vec(const fsi_params *p, const fsi_pnode *map, const char *key, int n, double *v)
{
    FSI_CHECK(v && n > 0, FSI_ERR_ARG, "bad vector arguments for key '%s'", key ? key : "(null)");
    char what[64];
    snprintf(what, sizeof what, "a sequence of %d numbers", n);
    const fsi_pnode *node;
    int count;
    FSI_CALL(need(p, map, key, what, &node));
    FSI_CALL(conv_reals(node, n, n, v, &count));
    return FSI_OK;
}

fsi_err fsi_params_vec_opt(fsi_params *p, const fsi_pnode *map, const char *key, int n,
                           const double *def, double *v)
{
    FSI_CHECK(v && def && n > 0, FSI_ERR_ARG, "bad vector arguments for key '%s'",
              key ? key : "(null)");
    const fsi_pnode *node;
    int count;
    FSI_CALL(lookup(p, map, key, &node));
    if (node) {
        FSI_CALL(conv_reals(node, n, n, v, &count));
        return FSI_OK;
    }
    FSI_CALL(insert_reals(map, key, n, def));
    memcpy(v, def, (size_t)n * sizeof(*v));
    return FSI_OK;
}

fsi_err fsi_params_realseq(const fsi_params *p, const fsi_pnode *map, const char *key, int nmax,
                           double *v, int *n)
{
    FSI_CHECK(v && n && nmax >= 0, FSI_ERR_ARG, "bad sequence arguments for key '%s'",
              key ? key : "(null)");
    char what[64];
    snprintf(what, sizeof what, "a sequence of at most %d numbers", nmax);
    const fsi_pnode *node;
    FSI_CALL(need(p, map, key, what, &node));
    FSI_CALL(conv_reals(node, 0, nmax, v, n));
    return FSI_OK;
}

fsi_err fsi_params_realseq_opt(fsi_params *p, const fsi_pnode *map, const char *key, int nmax,
                               int ndef, const double *def, double *v, int *n)
{
    FSI_CHECK(v && n && ndef >= 0 && ndef <= nmax && (def || ndef == 0), FSI_ERR_ARG,
              "bad sequence arguments for key '%s'", key ? key : "(null)");
    const fsi_pnode *node;
    FSI_CALL(lookup(p, map, key, &node));
    if (node) {
        FSI_CALL(conv_reals(node, 0, nmax, v, n));
        return FSI_OK;
    }
    FSI_CALL(insert_reals(map, key, ndef, def));
    if (ndef > 0) {
        memcpy(v, def, (size_t)ndef * sizeof(*v));
    }
    *n = ndef;
    return FSI_OK;
}

fsi_err fsi_params_map(const fsi_params *p, const fsi_pnode *map, const char *key,
                       const fsi_pnode **out)
{
    FSI_CHECK(out, FSI_ERR_ARG, "NULL output for key '%s'", key ? key : "(null)");
    FSI_CALL(need(p, map, key, "a mapping", out));
    FSI_CALL(want_kind(*out, PN_MAP, "a mapping"));
    return FSI_OK;
}

static fsi_err opt_collection(fsi_params *p, const fsi_pnode *map, const char *key, enum pkind kind,
                              const char *what, const fsi_pnode **out)
{
    FSI_CHECK(out, FSI_ERR_ARG, "NULL output for key '%s'", key ? key : "(null)");
    FSI_CALL(lookup(p, map, key, out));
    if (*out) {
        FSI_CALL(want_kind(*out, kind, what));
        return FSI_OK;
    }
    fsi_pnode *c;
    FSI_CALL(insert(map, key, kind, NULL, &c));
    *out = c;
    return FSI_OK;
}

fsi_err fsi_params_map_opt(fsi_params *p, const fsi_pnode *map, const char *key,
                           const fsi_pnode **out)
{
    FSI_CALL(opt_collection(p, map, key, PN_MAP, "a mapping", out));
    return FSI_OK;
}

fsi_err fsi_params_seq(const fsi_params *p, const fsi_pnode *map, const char *key,
                       const fsi_pnode **out)
{
    FSI_CHECK(out, FSI_ERR_ARG, "NULL output for key '%s'", key ? key : "(null)");
    FSI_CALL(need(p, map, key, "a sequence", out));
    FSI_CALL(want_kind(*out, PN_SEQ, "a sequence"));
    return FSI_OK;
}

fsi_err fsi_params_seq_opt(fsi_params *p, const fsi_pnode *map, const char *key,
                           const fsi_pnode **out)
{
    FSI_CALL(opt_collection(p, map, key, PN_SEQ, "a sequence", out));
    return FSI_OK;
}

fsi_err fsi_params_require(const fsi_params *p, const fsi_pnode *map, const char *key, int cond,
                           const char *fmt, ...)
{
    if (cond) {
        return FSI_OK;
    }
    FSI_CHECK(p && map && fmt, FSI_ERR_ARG, "fsi_params_require: NULL argument");
    const fsi_pnode *at = map;
    char path[PARAMS_PATH], msg[PARAMS_MSG / 2];
    snprintf(path, sizeof path, "%s", map->path);
    if (key) {
        prm_keypath(path, sizeof path, map, key);
        const fsi_pnode *c = prm_find_key(map, key);
        at = c ? c : map;
    }
    va_list ap;
    va_start(ap, fmt);
    vsnprintf(msg, sizeof msg, fmt, ap);
    va_end(ap);
    if (!path[0]) {
        return NERR(at, "top level: %s", msg);
    }
    return NERR(at, "key '%s': %s", path, msg);
}
