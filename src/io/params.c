/* SPDX-License-Identifier: MIT
 * io/params.c - the deck tree: nodes (allocation, paths, moves), the deck's lifecycle
 * and navigation (fsi_pnode_*). Parsing is in params_yaml.c, --set in params_set.c, the getters in
 * params_get.c, messages and the unknown-key check in params_diag.c, writing in params_write.c
 * (io/params_impl.h describes the tree). */
#include <stdio.h>
#include <string.h>

#include "core/mem.h"
#include "io/params_impl.h"

char *prm_dup_n(const char *s, size_t n)
{
    char *d = fsi_malloc("params", n + 1, 1);
    if (d) {
        memcpy(d, s, n);
        d[n] = '\0';
    }
    return d;
}

char *prm_dup(const char *s)
{
    return prm_dup_n(s, strlen(s));
}

void *prm_grow(void *arr, int *cap, int need, size_t size)
{
    if (need <= *cap) {
        return arr;
    }
    int nc = *cap ? 2 * *cap : 4;
    while (nc < need) {
        nc *= 2;
    }
    void *a = fsi_realloc("params", arr, (size_t)nc, size);
    if (a) {
        *cap = nc;
    }
    return a;
}

/* --- tree ---------------------------------------------------------------------------------- */

static char *make_path(const fsi_pnode *parent, const char *key, int index)
{
    if (!parent) {
        return prm_dup("");
    }
    const size_t lp = strlen(parent->path);
    const size_t n = lp + (key ? strlen(key) + 2 : 24);
    char *s = fsi_malloc("params", n, 1);
    if (!s) {
        return NULL;
    }
    if (key) {
        snprintf(s, n, "%s%s%s", parent->path, lp ? "." : "", key);
    } else {
        snprintf(s, n, "%s[%d]", parent->path, index);
    }
    return s;
}

/* Free what @p n owns besides its children and value, then @p n. */
static void node_free_own(fsi_pnode *n)
{
    for (int k = 0; k < n->nasked; k++) {
        fsi_free(n->asked[k]);
    }
    fsi_free(n->asked);
    fsi_free(n->taken_for);
    fsi_free(n->taken_what);
    fsi_free(n->key);
    fsi_free(n->path);
    fsi_free(n);
}

static void node_clear(fsi_pnode *n)
{
    for (int i = 0; i < n->n; i++) {
        fsi_pnode *c = n->child[i];
        node_clear(c);
        node_free_own(c);
    }
    fsi_free(n->child);
    fsi_free(n->value);
    n->child = NULL;
    n->n = n->cap = 0;
    n->value = NULL;
}

void prm_node_free(fsi_pnode *n)
{
    if (!n) {
        return;
    }
    node_clear(n);
    node_free_own(n);
}

fsi_pnode *prm_node_add(fsi_pnode *parent, const char *key, const char *file, int line, int col)
{
    fsi_pnode *c = fsi_malloc("params", 1, sizeof(*c));
    if (!c) {
        return NULL;
    }
    c->kind = PN_SCALAR;
    c->plain = 1;
    c->file = c->kfile = file;
    c->line = c->kline = line;
    c->col = c->kcol = col;
    c->index = (parent && !key) ? parent->n : -1;
    c->parent = parent;
    c->key = key ? prm_dup(key) : NULL;
    c->path = make_path(parent, key, c->index);
    fsi_pnode **a =
        parent ? prm_grow(parent->child, &parent->cap, parent->n + 1, sizeof(*a)) : NULL;
    if (!c->path || (key && !c->key) || (parent && !a)) {
        fsi_free(c->key);
        fsi_free(c->path);
        fsi_free(c);
        return NULL;
    }
    if (parent) {
        parent->child = a;
        parent->child[parent->n++] = c;
    }
    return c;
}

fsi_pnode *prm_find_key(const fsi_pnode *map, const char *key)
{
    if (!map || map->kind != PN_MAP) {
        return NULL;
    }
    for (int i = 0; i < map->n; i++) {
        if (strcmp(map->child[i]->key, key) == 0) {
            return map->child[i];
        }
    }
    return NULL;
}

fsi_pnode *prm_find_taken(const fsi_pnode *map, const char *key)
{
    if (!map || map->kind != PN_MAP) {
        return NULL;
    }
    for (int i = 0; i < map->n; i++) {
        const fsi_pnode *c = map->child[i];
        if (c->taken_for && !c->refuted && strcmp(c->taken_for, key) == 0) {
            return map->child[i];
        }
    }
    return NULL;
}

/* Remember a key that was looked up but absent (best effort: only feeds suggestions). */
static void note_asked(fsi_pnode *map, const char *key)
{
    for (int k = 0; k < map->nasked; k++) {
        if (strcmp(map->asked[k], key) == 0) {
            return;
        }
    }
    char **a = prm_grow(map->asked, &map->capasked, map->nasked + 1, sizeof(*a));
    if (!a) {
        return;
    }
    map->asked = a;
    map->asked[map->nasked] = prm_dup(key);
    if (map->asked[map->nasked]) {
        map->nasked++;
    }
}

/* Recompute the paths below @p n (after a subtree moved); 0 when out of memory. */
static int repath(fsi_pnode *n)
{
    for (int i = 0; i < n->n; i++) {
        fsi_pnode *c = n->child[i];
        char *s = make_path(n, c->key, c->index);
        if (!s) {
            return 0;
        }
        fsi_free(c->path);
        c->path = s;
        if (!repath(c)) {
            return 0;
        }
    }
    return 1;
}

fsi_err prm_node_move(fsi_pnode *dst, fsi_pnode *src)
{
    node_clear(dst);
    dst->kind = src->kind;
    dst->plain = src->plain;
    dst->value = src->value;
    dst->child = src->child;
    dst->n = src->n;
    dst->cap = src->cap;
    dst->file = src->file;
    dst->line = src->line;
    dst->col = src->col;
    dst->used = 0;
    for (int i = 0; i < dst->n; i++) {
        dst->child[i]->parent = dst;
    }
    src->value = NULL;
    src->child = NULL;
    src->n = src->cap = 0;
    prm_node_free(src);
    FSI_CHECK(repath(dst), FSI_ERR_MEM, "cannot allocate deck key paths");
    return FSI_OK;
}

/* --- lifecycle (loading: params_yaml.c) ---------------------------------------------------- */

void fsi_params_destroy(fsi_params **p)
{
    if (!p || !*p) {
        return;
    }
    prm_node_free((*p)->root);
    fsi_free((*p)->file);
    fsi_free(*p);
    *p = NULL;
}

const fsi_pnode *fsi_params_root(const fsi_params *p)
{
    return p ? p->root : NULL;
}

const char *fsi_params_file(const fsi_params *p)
{
    return p ? p->file : NULL;
}

/* --- navigation ---------------------------------------------------------------------------- */

const fsi_pnode *fsi_pnode_child(const fsi_pnode *map, const char *key)
{
    if (!map || !key || map->kind != PN_MAP) {
        return NULL;
    }
    fsi_pnode *c = prm_find_key(map, key);
    if (c) {
        fsi_pnode_mark_used(c);
        return c;
    }
    note_asked((fsi_pnode *)map, key);
    return prm_find_taken(map, key); /* a typo standing in for the key (params_get.c need()) */
}

int fsi_pnode_is_map(const fsi_pnode *n)
{
    return n && n->kind == PN_MAP;
}

int fsi_pnode_is_seq(const fsi_pnode *n)
{
    return n && n->kind == PN_SEQ;
}

int fsi_pnode_is_scalar(const fsi_pnode *n)
{
    return n && n->kind == PN_SCALAR;
}

int fsi_pnode_seq_len(const fsi_pnode *n)
{
    return fsi_pnode_is_seq(n) ? n->n : 0;
}

const fsi_pnode *fsi_pnode_seq_at(const fsi_pnode *n, int i)
{
    return fsi_pnode_is_seq(n) && i >= 0 && i < n->n ? n->child[i] : NULL;
}

int fsi_pnode_map_len(const fsi_pnode *n)
{
    return fsi_pnode_is_map(n) ? n->n : 0;
}

const char *fsi_pnode_map_key(const fsi_pnode *n, int i)
{
    return fsi_pnode_is_map(n) && i >= 0 && i < n->n ? n->child[i]->key : NULL;
}

const fsi_pnode *fsi_pnode_map_value(const fsi_pnode *n, int i)
{
    return fsi_pnode_is_map(n) && i >= 0 && i < n->n ? n->child[i] : NULL;
}

const char *fsi_pnode_scalar(const fsi_pnode *n)
{
    return fsi_pnode_is_scalar(n) ? n->value : NULL;
}

const char *fsi_pnode_path(const fsi_pnode *n)
{
    return n ? n->path : NULL;
}

const char *fsi_pnode_file(const fsi_pnode *n)
{
    return n ? n->file : NULL;
}

int fsi_pnode_line(const fsi_pnode *n)
{
    return n ? n->line : 0;
}

int fsi_pnode_col(const fsi_pnode *n)
{
    return n ? n->col : 0;
}

void fsi_pnode_mark_used(const fsi_pnode *n)
{
    if (n) {
        fsi_pnode *m = (fsi_pnode *)n;
        m->used = 1;
        m->refuted = m->refuted || m->taken_for != NULL; /* read as itself: no typo */
    }
}

void fsi_pnode_mark_tree_used(const fsi_pnode *n)
{
    if (!n) {
        return;
    }
    fsi_pnode_mark_used(n);
    for (int i = 0; i < n->n; i++) {
        fsi_pnode_mark_tree_used(n->child[i]);
    }
}
