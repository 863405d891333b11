/* SPDX-License-Identifier: MIT
 * io/params_diag.c - deck error messages: "<file>:<line>:<col>: " locations, key paths
 * and value descriptions, the did-you-mean rule (edit distance), and the unknown-key check
 * (fsi_params_check_unused). */
#include <limits.h>
#include <stdarg.h>
#include <stdio.h>
#include <string.h>

#include "core/mem.h"
#include "io/params_impl.h"

void prm_keypath(char *buf, size_t sz, const fsi_pnode *map, const char *key)
{
    snprintf(buf, sz, "%s%s%s", map->path, map->path[0] ? "." : "", key);
}

const char *prm_label(const fsi_pnode *n, char *buf, size_t sz)
{
    if (!n->path[0]) {
        return "top level";
    }
    snprintf(buf, sz, "key '%s'", n->path);
    return buf;
}

const char *prm_describe(const fsi_pnode *n, char *buf, size_t sz)
{
    if (n->kind == PN_MAP) {
        return "a mapping";
    }
    if (n->kind == PN_SEQ) {
        return "a sequence";
    }
    if (!n->value || !n->value[0]) {
        return "an empty value";
    }
    size_t len = strcspn(n->value, "\r\n");
    const int cut = len > 60 || n->value[len] != '\0';
    if (len > 60) {
        len = 60;
    }
    snprintf(buf, sz, "'%.*s%s'", (int)len, n->value, cut ? "..." : "");
    return buf;
}

fsi_err prm_report(const char *sfile, int sline, const char *func, const char *prefix,
                   const char *fmt, va_list ap)
{
    char msg[PARAMS_MSG];
    const int k = snprintf(msg, sizeof msg, "%s", prefix);
    if (k >= 0 && (size_t)k < sizeof msg) {
        vsnprintf(msg + k, sizeof msg - (size_t)k, fmt, ap);
    }
    fsi_err_set(FSI_ERR_CONFIG, sfile, sline, func, "%s", msg);
    return FSI_ERR_CONFIG;
}

fsi_err prm_perr(const char *sfile, int sline, const char *func, const char *file, int line,
                 int col, const char *fmt, ...)
{
    char prefix[PARAMS_PATH];
    snprintf(prefix, sizeof prefix, "%s:%d:%d: ", file, line, col);
    va_list ap;
    va_start(ap, fmt);
    const fsi_err e = prm_report(sfile, sline, func, prefix, fmt, ap);
    va_end(ap);
    return e;
}

/* The typo stand-in made first (params_get.c need()) in the tree below @p n, or @p best. */
static const fsi_pnode *first_taken(const fsi_pnode *n, const fsi_pnode *best)
{
    for (int i = 0; i < n->n; i++) {
        const fsi_pnode *c = n->child[i];
        if (c->taken_for && (!best || c->taken_seq < best->taken_seq)) {
            best = c;
        }
        best = first_taken(c, best);
    }
    return best;
}

/* The missing-key error of stand-in @p t, at its mapping. */
static fsi_err taken_missing(const char *sfile, int sline, const char *func, const fsi_pnode *t)
{
    const fsi_pnode *map = t->parent;
    char path[PARAMS_PATH];
    prm_keypath(path, sizeof path, map, t->taken_for);
    return prm_perr(sfile, sline, func, map->file, map->line, map->col,
                    "missing required key '%s' (expected %s)", path, t->taken_what);
}

fsi_err prm_nerr(const char *sfile, int sline, const char *func, const fsi_pnode *n,
                 const char *fmt, ...)
{
    const fsi_pnode *root = n;
    while (root->parent) {
        root = root->parent;
    }
    const fsi_pnode *t = first_taken(root, NULL);
    if (t) {
        return taken_missing(sfile, sline, func, t);
    }
    char prefix[PARAMS_PATH];
    snprintf(prefix, sizeof prefix, "%s:%d:%d: ", n->file, n->line, n->col);
    va_list ap;
    va_start(ap, fmt);
    const fsi_err e = prm_report(sfile, sline, func, prefix, fmt, ap);
    va_end(ap);
    return e;
}

fsi_err prm_missing(const char *sfile, int sline, const char *func, const fsi_pnode *map,
                    const char *key, const char *what)
{
    char path[PARAMS_PATH];
    prm_keypath(path, sizeof path, map, key);
    return prm_nerr(sfile, sline, func, map, "missing required key '%s' (expected %s)", path, what);
}

/* --- did you mean -------------------------------------------------------------------------- */

/* Optimal string alignment distance (edits incl. transpositions); large for long strings. */
static int edit_distance(const char *a, const char *b)
{
    enum { MAXL = 64 };
    const int la = (int)strlen(a), lb = (int)strlen(b);
    if (la > MAXL || lb > MAXL) {
        return INT_MAX;
    }
    int d[3][MAXL + 1]; /* rows i-2, i-1, i (cyclic) */
    for (int j = 0; j <= lb; j++) {
        d[0][j] = j;
    }
    for (int i = 1; i <= la; i++) {
        int *cur = d[i % 3], *prev = d[(i - 1) % 3], *pp = d[(i + 1) % 3];
        cur[0] = i;
        for (int j = 1; j <= lb; j++) {
            const int cost = a[i - 1] != b[j - 1];
            int m = prev[j] + 1;
            if (cur[j - 1] + 1 < m) {
                m = cur[j - 1] + 1;
            }
            if (prev[j - 1] + cost < m) {
                m = prev[j - 1] + cost;
            }
            if (i > 1 && j > 1 && a[i - 1] == b[j - 2] && a[i - 2] == b[j - 1] &&
                pp[j - 2] + 1 < m) {
                m = pp[j - 2] + 1;
            }
            cur[j] = m;
        }
    }
    return d[la % 3][lb];
}

const char *prm_closest(const char *word, const char *const *names, int n, const char *best,
                        int *bestd)
{
    for (int k = 0; k < n; k++) {
        const int dist = edit_distance(word, names[k]);
        if (dist <= 2 && dist < (int)strlen(word) && dist < *bestd && dist > 0) {
            *bestd = dist;
            best = names[k];
        }
    }
    return best;
}

fsi_pnode *prm_typo_of(const fsi_pnode *map, const char *key)
{
    fsi_pnode *t = NULL;
    int bestd = INT_MAX;
    for (int i = 0; i < map->n; i++) {
        fsi_pnode *c = map->child[i];
        if (!c->used && !c->taken_for && prm_closest(c->key, &key, 1, NULL, &bestd)) {
            t = c;
        }
    }
    return t;
}

/* --- unknown keys -------------------------------------------------------------------------- */

struct unused {
    char msg[PARAMS_MSG - 64];
    size_t len;
    int count, shown;
};

static void note_line(struct unused *u, const char *line)
{
    const size_t ll = strlen(line);
    if (u->shown == u->count && u->len + ll < sizeof u->msg) {
        memcpy(u->msg + u->len, line, ll + 1);
        u->len += ll;
        u->shown++;
    }
    u->count++;
}

/* Entry @p c of @p map was never read: "unknown key", with the closest key read or asked for -
 * or, for a typo stand-in (params_get.c need()), the missing key it stood in for. */
static void note_unused(struct unused *u, const fsi_pnode *map, const fsi_pnode *c)
{
    const char *best = c->taken_for;
    if (!best) {
        int bestd = INT_MAX;
        for (int i = 0; i < map->n; i++) {
            if (map->child[i]->used) {
                const char *name = map->child[i]->key;
                best = prm_closest(c->key, &name, 1, best, &bestd);
            }
        }
        best = prm_closest(c->key, (const char *const *)map->asked, map->nasked, best, &bestd);
    }
    char line[PARAMS_MSG / 2];
    snprintf(line, sizeof line, "%s%s:%d:%d: unknown key '%s'%s%s%s", u->count ? "\n" : "",
             c->kfile, c->kline, c->kcol, c->path, best ? " (did you mean '" : "", best ? best : "",
             best ? "'?)" : "");
    note_line(u, line);
}

/* A typo stand-in that was read under its own name after all: its key is missing. */
static void note_refuted(struct unused *u, const fsi_pnode *map, const fsi_pnode *c)
{
    char path[PARAMS_PATH], line[PARAMS_MSG];
    prm_keypath(path, sizeof path, map, c->taken_for);
    snprintf(line, sizeof line, "%s%s:%d:%d: missing required key '%s' (expected %s)",
             u->count ? "\n" : "", map->file, map->line, map->col, path, c->taken_what);
    note_line(u, line);
}

static void scan_unused(struct unused *u, const fsi_pnode *n)
{
    for (int i = 0; i < n->n; i++) {
        const fsi_pnode *c = n->child[i];
        if (n->kind == PN_MAP && !c->used) {
            note_unused(u, n, c);
            continue;
        }
        if (c->refuted) {
            note_refuted(u, n, c);
        }
        scan_unused(u, c);
    }
}

fsi_err fsi_params_check_unused(const fsi_params *p)
{
    FSI_CHECK(p, FSI_ERR_ARG, "fsi_params_check_unused: NULL deck");
    struct unused *u = fsi_malloc("params", 1, sizeof(*u));
    FSI_CHECK(u, FSI_ERR_MEM, "cannot allocate the unknown-key report");
    scan_unused(u, p->root);
    char msg[PARAMS_MSG];
    snprintf(msg, sizeof msg, "%s", u->msg);
    if (u->shown < u->count) {
        const size_t len = strlen(msg);
        snprintf(msg + len, sizeof msg - len, "\n(and %d more unknown keys)", u->count - u->shown);
    }
    const int count = u->count;
    fsi_free(u);
    FSI_CHECK(count == 0, FSI_ERR_CONFIG, "%s", msg);
    return FSI_OK;
}
