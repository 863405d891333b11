/* SPDX-License-Identifier: MIT
 * io/params.c - YAML deck tree (libyaml event parser and emitter), --set overrides, typed getters
 * and the unknown-key check.
 *
 * The tree keeps every scalar as text plus its style (plain or quoted), so that writing it back
 * with the libyaml emitter and loading it again gives the same tree. Each node knows the location
 * of its value and, for mapping entries, of its key; errors about a value point at the value,
 * "missing" errors at the enclosing mapping and "unknown key" errors at the key. The 'used' flag
 * lives on mapping entries and is set through const pointers (the tree is logically read-only
 * for the application; usage tracking is bookkeeping). */
#include "io/params.h"

#include <ctype.h>
#include <errno.h>
#include <limits.h>
#include <math.h>
#include <stdarg.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>
#include <yaml.h>

#include "core/mem.h"

#define PARAMS_MAX_DEPTH 200 /* nesting limit, keeps the recursive builder off the stack limit */
#define PARAMS_MAX_SEGS 64   /* key segments in one --set path */
#define PARAMS_MSG 1024      /* err.c keeps the first 1024 bytes of a message */
#define PARAMS_PATH 512      /* key paths in messages */
#define PARAMS_DESC 80       /* a quoted, shortened value in messages */

enum pkind { PN_SCALAR, PN_SEQ, PN_MAP };

struct fsi_pnode {
    enum pkind kind;
    int used;  /* mapping entry read by the application */
    int plain; /* scalar was plain (unquoted) in the source */
    const char *file;
    int line, col; /* location of the value */
    const char *kfile;
    int kline, kcol; /* location of the key (mapping entries) */
    char *key;       /* key in the parent mapping, or NULL */
    int index;       /* index in the parent sequence, or -1 */
    char *path;      /* "bodies[0].material.E"; "" for the root */
    char *value;     /* scalar text */
    fsi_pnode **child;
    int n, cap;
    char **asked; /* keys looked up here but absent: candidates for "did you mean" */
    int nasked, capasked;
    fsi_pnode *parent;
};

struct fsi_params {
    char *file;
    fsi_pnode *root;
    int nset; /* --set calls so far (their ordinal is the line of their nodes) */
};

static const char set_file[] = "--set";

/* --- small helpers ------------------------------------------------------------------------- */

static char *dup_n(const char *s, size_t n)
{
    char *d = fsi_malloc("params", n + 1, 1);
    if (d) {
        memcpy(d, s, n);
        d[n] = '\0';
    }
    return d;
}

static char *dup_s(const char *s)
{
    return dup_n(s, strlen(s));
}

/* Grow an array to hold @p need elements; returns the (possibly moved) array or NULL. */
static void *grow(void *arr, int *cap, int need, size_t size)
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

static int ieq(const char *a, const char *b)
{
    for (; *a && *b; a++, b++) {
        if (tolower((unsigned char)*a) != tolower((unsigned char)*b)) {
            return 0;
        }
    }
    return *a == *b;
}

static char *make_path(const fsi_pnode *parent, const char *key, int index)
{
    if (!parent) {
        return dup_s("");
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

static void keypath(char *buf, size_t sz, const fsi_pnode *map, const char *key)
{
    snprintf(buf, sz, "%s%s%s", map->path, map->path[0] ? "." : "", key);
}

/* "key 'a.b'" or "top level", for messages. */
static const char *label(const fsi_pnode *n, char *buf, size_t sz)
{
    if (!n->path[0]) {
        return "top level";
    }
    snprintf(buf, sz, "key '%s'", n->path);
    return buf;
}

/* "a mapping", "a sequence", "an empty value" or the quoted (shortened) scalar. */
static const char *describe(const fsi_pnode *n, char *buf, size_t sz)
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

/* Record a deck error "<prefix><message>" (FSI_ERR_CONFIG) from source line @p sline. */
static fsi_err report(int sline, const char *func, const char *prefix, const char *fmt, va_list ap)
{
    char msg[PARAMS_MSG];
    const int k = snprintf(msg, sizeof msg, "%s", prefix);
    if (k >= 0 && (size_t)k < sizeof msg) {
        vsnprintf(msg + k, sizeof msg - (size_t)k, fmt, ap);
    }
    fsi_err_set(FSI_ERR_CONFIG, __FILE__, sline, func, "%s", msg);
    return FSI_ERR_CONFIG;
}

static fsi_err perr_(int sline, const char *func, const char *file, int line, int col,
                     const char *fmt, ...) __attribute__((format(printf, 6, 7)));
static fsi_err perr_(int sline, const char *func, const char *file, int line, int col,
                     const char *fmt, ...)
{
    char prefix[PARAMS_PATH];
    snprintf(prefix, sizeof prefix, "%s:%d:%d: ", file, line, col);
    va_list ap;
    va_start(ap, fmt);
    const fsi_err e = report(sline, func, prefix, fmt, ap);
    va_end(ap);
    return e;
}

/* A deck error at a location / at the value of node n; evaluates to FSI_ERR_CONFIG. */
#define PERR(file, line, col, ...) perr_(__LINE__, __func__, (file), (line), (col), __VA_ARGS__)
#define NERR(n, ...) PERR((n)->file, (n)->line, (n)->col, __VA_ARGS__)

/* --- tree ---------------------------------------------------------------------------------- */

static void node_clear(fsi_pnode *n)
{
    for (int i = 0; i < n->n; i++) {
        fsi_pnode *c = n->child[i];
        node_clear(c);
        for (int k = 0; k < c->nasked; k++) {
            fsi_free(c->asked[k]);
        }
        fsi_free(c->asked);
        fsi_free(c->key);
        fsi_free(c->path);
        fsi_free(c);
    }
    fsi_free(n->child);
    fsi_free(n->value);
    n->child = NULL;
    n->n = n->cap = 0;
    n->value = NULL;
}

static void node_free(fsi_pnode *n)
{
    if (!n) {
        return;
    }
    node_clear(n);
    for (int k = 0; k < n->nasked; k++) {
        fsi_free(n->asked[k]);
    }
    fsi_free(n->asked);
    fsi_free(n->key);
    fsi_free(n->path);
    fsi_free(n);
}

/* New empty scalar node appended to @p parent (a mapping if @p key, else a sequence; NULL for a
 * root). Its value location starts equal to the key location. NULL when out of memory. */
static fsi_pnode *node_add(fsi_pnode *parent, const char *key, const char *file, int line, int col)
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
    c->key = key ? dup_s(key) : NULL;
    c->path = make_path(parent, key, c->index);
    fsi_pnode **a = parent ? grow(parent->child, &parent->cap, parent->n + 1, sizeof(*a)) : NULL;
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

static fsi_pnode *find_key(const fsi_pnode *map, const char *key)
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

/* Remember a key that was looked up but absent (best effort: only feeds suggestions). */
static void note_asked(fsi_pnode *map, const char *key)
{
    for (int k = 0; k < map->nasked; k++) {
        if (strcmp(map->asked[k], key) == 0) {
            return;
        }
    }
    char **a = grow(map->asked, &map->capasked, map->nasked + 1, sizeof(*a));
    if (!a) {
        return;
    }
    map->asked = a;
    map->asked[map->nasked] = dup_s(key);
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

/* Replace the value of @p dst by the detached tree @p src (freed). Key and path of dst stay. */
static fsi_err node_move(fsi_pnode *dst, fsi_pnode *src)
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
    node_free(src);
    FSI_CHECK(repath(dst), FSI_ERR_MEM, "cannot allocate deck key paths");
    return FSI_OK;
}

/* --- parsing ------------------------------------------------------------------------------- */

struct builder {
    yaml_parser_t y;
    const char *file; /* file name stored in the nodes */
    const char *text; /* input, for reader-error offsets */
    size_t len;
    const char *assign; /* the --set assignment being parsed, or NULL for a deck */
    int line0, col0;    /* --set: line of the nodes, column offset of the value */
    int block_root;     /* the top node is a block collection */
};

static void mark_loc(const struct builder *b, yaml_mark_t m, int *line, int *col)
{
    if (b->assign) {
        *line = b->line0;
        *col = (int)m.column + 1 + b->col0;
    } else {
        *line = (int)m.line + 1;
        *col = (int)m.column + 1;
    }
}

static fsi_err berr_(int sline, const char *func, const struct builder *b, yaml_mark_t m,
                     const char *fmt, ...) __attribute__((format(printf, 5, 6)));
static fsi_err berr_(int sline, const char *func, const struct builder *b, yaml_mark_t m,
                     const char *fmt, ...)
{
    char prefix[PARAMS_MSG / 2];
    int line, col;
    mark_loc(b, m, &line, &col);
    if (b->assign) {
        snprintf(prefix, sizeof prefix, "--set %s: column %d: ", b->assign, col);
    } else {
        snprintf(prefix, sizeof prefix, "%s:%d:%d: ", b->file, line, col);
    }
    va_list ap;
    va_start(ap, fmt);
    const fsi_err e = report(sline, func, prefix, fmt, ap);
    va_end(ap);
    return e;
}

#define BERR(b, mark, ...) berr_(__LINE__, __func__, (b), (mark), __VA_ARGS__)

static fsi_err syntax_error(const struct builder *b)
{
    const yaml_parser_t *y = &b->y;
    FSI_CHECK(y->error != YAML_MEMORY_ERROR, FSI_ERR_MEM, "%s: out of memory parsing YAML",
              b->assign ? b->assign : b->file);
    yaml_mark_t m = y->problem_mark;
    char extra[PARAMS_PATH] = "";
    if (y->error == YAML_READER_ERROR) {
        /* reader errors carry a byte offset, not a mark */
        memset(&m, 0, sizeof m);
        for (size_t i = 0; i < y->problem_offset && i < b->len; i++) {
            if (b->text[i] == '\n') {
                m.line++;
                m.column = 0;
            } else {
                m.column++;
            }
        }
        if (y->problem_value != -1) {
            snprintf(extra, sizeof extra, " (byte 0x%02x)", (unsigned)y->problem_value & 0xffu);
        }
    } else if (y->error == YAML_SCANNER_ERROR && m.index < b->len && b->text[m.index] == '\t') {
        snprintf(extra, sizeof extra, " (a tab; YAML indents with spaces only)");
    } else if (y->context) {
        int cl, cc;
        mark_loc(b, y->context_mark, &cl, &cc);
        if (b->assign) {
            snprintf(extra, sizeof extra, " (%s at column %d)", y->context, cc);
        } else {
            snprintf(extra, sizeof extra, " (%s at line %d, column %d)", y->context, cl, cc);
        }
    }
    return BERR(b, m, "%s%s", y->problem ? y->problem : "invalid YAML", extra);
}

static fsi_err next_event(struct builder *b, yaml_event_t *ev)
{
    if (!yaml_parser_parse(&b->y, ev)) {
        return syntax_error(b);
    }
    return FSI_OK;
}

/* Fill @p n from the node whose first event is *ev (consumed; *ev is reused as scratch). */
static fsi_err build(struct builder *b, yaml_event_t *ev, fsi_pnode *n, int depth)
{
    fsi_err e = FSI_OK;
    const yaml_mark_t start = ev->start_mark;
    mark_loc(b, start, &n->line, &n->col);
    n->file = b->file;
    if (ev->type == YAML_ALIAS_EVENT) {
        e = BERR(b, start, "YAML alias '*%s' is not supported; write the value out",
                 (const char *)ev->data.alias.anchor);
        yaml_event_delete(ev);
        return e;
    }
    if (ev->type == YAML_SCALAR_EVENT) {
        const char *s = (const char *)ev->data.scalar.value;
        const size_t len = ev->data.scalar.length;
        if (memchr(s, '\0', len)) {
            yaml_event_delete(ev);
            return BERR(b, start, "value contains a NUL character");
        }
        n->kind = PN_SCALAR;
        n->plain = ev->data.scalar.style == YAML_PLAIN_SCALAR_STYLE;
        n->value = dup_n(s, len);
        yaml_event_delete(ev);
        FSI_CHECK(n->value, FSI_ERR_MEM, "cannot allocate deck value");
        return FSI_OK;
    }
    const int is_map = ev->type == YAML_MAPPING_START_EVENT;
    if (!is_map && ev->type != YAML_SEQUENCE_START_EVENT) {
        yaml_event_delete(ev);
        return BERR(b, start, "unexpected YAML event");
    }
    if (depth == 0) {
        b->block_root = is_map ? ev->data.mapping_start.style == YAML_BLOCK_MAPPING_STYLE
                               : ev->data.sequence_start.style == YAML_BLOCK_SEQUENCE_STYLE;
    }
    yaml_event_delete(ev);
    n->kind = is_map ? PN_MAP : PN_SEQ;
    if (depth >= PARAMS_MAX_DEPTH) {
        return BERR(b, start, "nesting deeper than %d levels", PARAMS_MAX_DEPTH);
    }
    for (;;) {
        FSI_CALL(next_event(b, ev));
        if (ev->type == YAML_SEQUENCE_END_EVENT || ev->type == YAML_MAPPING_END_EVENT) {
            yaml_event_delete(ev);
            return FSI_OK;
        }
        int line, col;
        mark_loc(b, ev->start_mark, &line, &col);
        if (!is_map) {
            fsi_pnode *c = node_add(n, NULL, b->file, line, col);
            if (!c) {
                yaml_event_delete(ev);
                FSI_CHECK(0, FSI_ERR_MEM, "cannot allocate deck node");
            }
            FSI_CALL(build(b, ev, c, depth + 1));
            continue;
        }
        const yaml_mark_t km = ev->start_mark;
        if (ev->type != YAML_SCALAR_EVENT) {
            e = ev->type == YAML_ALIAS_EVENT
                    ? BERR(b, km, "YAML alias '*%s' is not supported; write the value out",
                           (const char *)ev->data.alias.anchor)
                    : BERR(b, km, "a mapping key must be a scalar");
            yaml_event_delete(ev);
            return e;
        }
        const char *key = (const char *)ev->data.scalar.value;
        const fsi_pnode *dup = find_key(n, key);
        if (dup || memchr(key, '\0', ev->data.scalar.length)) {
            char path[PARAMS_PATH];
            keypath(path, sizeof path, n, key);
            e = dup ? BERR(b, km, "duplicate key '%s' (first at line %d, column %d)", path,
                           dup->kline, dup->kcol)
                    : BERR(b, km, "key contains a NUL character");
            yaml_event_delete(ev);
            return e;
        }
        fsi_pnode *c = node_add(n, key, b->file, line, col);
        yaml_event_delete(ev);
        FSI_CHECK(c, FSI_ERR_MEM, "cannot allocate deck node");
        FSI_CALL(next_event(b, ev));
        FSI_CALL(build(b, ev, c, depth + 1));
    }
}

/* Parse the whole input into @p root; *empty = 1 if the stream holds no document. */
static fsi_err parse_stream(struct builder *b, fsi_pnode *root, int *empty)
{
    yaml_event_t ev;
    *empty = 0;
    FSI_CALL(next_event(b, &ev)); /* stream start */
    yaml_event_delete(&ev);
    FSI_CALL(next_event(b, &ev)); /* document start or stream end */
    if (ev.type == YAML_STREAM_END_EVENT) {
        yaml_event_delete(&ev);
        *empty = 1;
        return FSI_OK;
    }
    yaml_event_delete(&ev);
    FSI_CALL(next_event(b, &ev));
    FSI_CALL(build(b, &ev, root, 0));
    FSI_CALL(next_event(b, &ev)); /* document end */
    yaml_event_delete(&ev);
    FSI_CALL(next_event(b, &ev));
    if (ev.type != YAML_STREAM_END_EVENT) {
        const yaml_mark_t m = ev.start_mark;
        yaml_event_delete(&ev);
        return BERR(b, m, "a second YAML document; %s holds exactly one",
                    b->assign ? "a value" : "the deck");
    }
    yaml_event_delete(&ev);
    return FSI_OK;
}

/* Run the parser of @p b (input set up by the caller) into @p root. */
static fsi_err parse_into(struct builder *b, fsi_pnode *root, int *empty)
{
    FSI_CHECK(yaml_parser_initialize(&b->y), FSI_ERR_MEM, "cannot initialise the YAML parser");
    yaml_parser_set_input_string(&b->y, (const unsigned char *)b->text, b->len);
    const fsi_err e = parse_stream(b, root, empty);
    yaml_parser_delete(&b->y);
    FSI_CALL(e);
    return FSI_OK;
}

static fsi_err load_mem(const char *name, const char *text, size_t len, fsi_params **out)
{
    fsi_params *p = fsi_malloc("params", 1, sizeof(*p));
    FSI_CHECK(p, FSI_ERR_MEM, "cannot allocate deck");
    p->file = dup_s(name);
    p->root = p->file ? node_add(NULL, NULL, p->file, 1, 1) : NULL;
    if (!p->root) {
        fsi_params_destroy(&p);
        FSI_CHECK(0, FSI_ERR_MEM, "cannot allocate deck");
    }
    struct builder b = {.file = p->file, .text = text, .len = len};
    int empty = 0;
    fsi_err e = parse_into(&b, p->root, &empty);
    char d[PARAMS_DESC];
    if (e == FSI_OK && empty) {
        e = PERR(p->file, 1, 1, "the deck is empty; expected a mapping of keys");
    } else if (e == FSI_OK && p->root->kind != PN_MAP) {
        e = NERR(p->root, "the top level of the deck must be a mapping of keys, got %s",
                 describe(p->root, d, sizeof d));
    }
    if (e != FSI_OK) {
        fsi_params_destroy(&p);
        FSI_CALL(e);
    }
    *out = p;
    return FSI_OK;
}

fsi_err fsi_params_load_string(const char *name, const char *text, fsi_params **out)
{
    FSI_CHECK(name && text && out, FSI_ERR_ARG, "fsi_params_load_string: NULL argument");
    *out = NULL;
    FSI_CALL(load_mem(name, text, strlen(text), out));
    return FSI_OK;
}

fsi_err fsi_params_load(const char *path, fsi_params **out)
{
    FSI_CHECK(path && out, FSI_ERR_ARG, "fsi_params_load: NULL argument");
    *out = NULL;
    FILE *f = fopen(path, "rb");
    FSI_CHECK(f, FSI_ERR_IO, "%s: cannot open deck: %s", path, strerror(errno));
    char *buf = NULL;
    int cap = 0;
    size_t len = 0;
    for (;;) {
        char *nb = grow(buf, &cap, (int)len + 4097, 1);
        if (!nb || cap > INT_MAX / 4) {
            fsi_free(nb ? nb : buf);
            fclose(f);
            FSI_CHECK(0, FSI_ERR_MEM, "%s: cannot allocate the deck text", path);
        }
        buf = nb;
        const size_t got = fread(buf + len, 1, (size_t)cap - len - 1, f);
        len += got;
        if (got == 0) {
            break;
        }
    }
    const int bad = ferror(f);
    const int saved = errno;
    fclose(f);
    if (bad) {
        fsi_free(buf);
        FSI_CHECK(0, FSI_ERR_IO, "%s: cannot read deck: %s", path, strerror(saved));
    }
    const fsi_err e = load_mem(path, buf, len, out);
    fsi_free(buf);
    FSI_CALL(e);
    return FSI_OK;
}

void fsi_params_destroy(fsi_params **p)
{
    if (!p || !*p) {
        return;
    }
    node_free((*p)->root);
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

/* --- --set --------------------------------------------------------------------------------- */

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
        c = find_key(cur, s);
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
        c = node_add(cur, cur->kind == PN_MAP ? s : NULL, set_file, line, sp->off[i] + 1);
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

    fsi_pnode *tmp = node_add(NULL, NULL, set_file, line, (int)(val - a) + 1);
    FSI_CHECK_GOTO(tmp, e, FSI_ERR_MEM, out_free_path, "cannot allocate --set value");
    struct builder b = {.file = set_file,
                        .text = val,
                        .len = strlen(val),
                        .assign = a,
                        .line0 = line,
                        .col0 = (int)(val - a)};
    int empty = 0;
    FSI_CALL_GOTO(parse_into(&b, tmp, &empty), e, out_free_tmp);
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
        dst = find_key(parent, last);
    } else {
        int idx = 0;
        seg_index(last, &idx);
        dst = idx < parent->n ? parent->child[idx] : NULL;
    }
    if (!dst) {
        dst = node_add(parent, parent->kind == PN_MAP ? last : NULL, set_file, line,
                       sp->off[sp->nseg - 1] + 1);
        FSI_CHECK_GOTO(dst, e, FSI_ERR_MEM, out_free_tmp, "cannot allocate deck node");
    }
    e = node_move(dst, tmp); /* frees tmp */
    fsi_free(sp);
    FSI_CALL(e);
    return FSI_OK;

out_free_tmp:
    node_free(tmp);
out_free_path:
    fsi_free(sp);
    return e;
}

/* --- navigation ---------------------------------------------------------------------------- */

const fsi_pnode *fsi_pnode_child(const fsi_pnode *map, const char *key)
{
    if (!map || !key || map->kind != PN_MAP) {
        return NULL;
    }
    fsi_pnode *c = find_key(map, key);
    if (c) {
        c->used = 1;
    } else {
        note_asked((fsi_pnode *)map, key);
    }
    return c;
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
        ((fsi_pnode *)n)->used = 1;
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

/* --- scalar conversion --------------------------------------------------------------------- */

static fsi_err want_kind(const fsi_pnode *n, enum pkind kind, const char *what)
{
    if (n->kind != kind) {
        char l[PARAMS_PATH], d[PARAMS_DESC];
        return NERR(n, "%s: expected %s, got %s", label(n, l, sizeof l), what,
                    describe(n, d, sizeof d));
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
        return NERR(n, "%s: must be finite, got %s", label(n, l, sizeof l),
                    describe(n, d, sizeof d));
    }
    if (!ok) {
        return NERR(n, "%s: expected a number, got %s", label(n, l, sizeof l),
                    describe(n, d, sizeof d));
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
                return NERR(n, "%s: integer out of range, got %s", label(n, l, sizeof l),
                            describe(n, d, sizeof d));
            }
            *v = (int)x;
            return FSI_OK;
        }
    }
    double r; /* 1e6, 2.0: a real with an integral value */
    if (parse_double(s, &r) && isfinite(r)) {
        if (r < INT_MIN || r > INT_MAX) {
            return NERR(n, "%s: integer out of range, got %s", label(n, l, sizeof l),
                        describe(n, d, sizeof d));
        }
        if ((double)(int)r == r) {
            *v = (int)r;
            return FSI_OK;
        }
    }
    return NERR(n, "%s: expected an integer, got %s", label(n, l, sizeof l),
                describe(n, d, sizeof d));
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
                label(n, l, sizeof l), describe(n, d, sizeof d));
}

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

/* Closest of names within 2 edits (and fewer edits than the word has letters), or NULL. */
static const char *closest(const char *word, const char *const *names, int n, const char *best,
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
    const char *best = closest(n->value, names, count, NULL, &bestd);
    return NERR(n, "%s: unknown value %s (allowed: %s)%s%s%s", label(n, l, sizeof l),
                describe(n, d, sizeof d), list, best ? "; did you mean '" : "", best ? best : "",
                best ? "'?" : "");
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
        return NERR(n, "%s: expected %s%d numbers, got %d", label(n, l, sizeof l),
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
        return NERR(map, "%s: expected a mapping (holding '%s'), got %s", label(map, l, sizeof l),
                    key, describe(map, d, sizeof d));
    }
    *out = fsi_pnode_child(map, key);
    return FSI_OK;
}

static fsi_err need(const fsi_params *p, const fsi_pnode *map, const char *key, const char *what,
                    const fsi_pnode **out)
{
    FSI_CALL(lookup(p, map, key, out));
    if (!*out) {
        char path[PARAMS_PATH];
        keypath(path, sizeof path, map, key);
        return NERR(map, "missing required key '%s' (expected %s)", path, what);
    }
    return FSI_OK;
}

/* Insert an absent key into @p map as a used node located at the mapping. */
static fsi_err insert(const fsi_pnode *map, const char *key, enum pkind kind, const char *text,
                      fsi_pnode **out)
{
    fsi_pnode *m = (fsi_pnode *)map;
    fsi_pnode *c = node_add(m, key, m->file, m->line, m->col);
    FSI_CHECK(c, FSI_ERR_MEM, "cannot allocate deck default");
    c->kind = kind;
    c->used = 1;
    if (text) {
        c->value = dup_s(text);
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
        keypath(path, sizeof path, map, key);
        const fsi_pnode *c = find_key(map, key);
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

/* --- unknown keys -------------------------------------------------------------------------- */

struct unused {
    char msg[PARAMS_MSG - 64];
    size_t len;
    int count, shown;
};

static void note_unused(struct unused *u, const fsi_pnode *map, const fsi_pnode *c)
{
    int bestd = INT_MAX;
    const char *best = NULL;
    for (int i = 0; i < map->n; i++) {
        if (map->child[i]->used) {
            const char *name = map->child[i]->key;
            best = closest(c->key, &name, 1, best, &bestd);
        }
    }
    best = closest(c->key, (const char *const *)map->asked, map->nasked, best, &bestd);
    char line[PARAMS_MSG / 2];
    snprintf(line, sizeof line, "%s%s:%d:%d: unknown key '%s'%s%s%s", u->count ? "\n" : "",
             c->kfile, c->kline, c->kcol, c->path, best ? " (did you mean '" : "", best ? best : "",
             best ? "'?)" : "");
    const size_t ll = strlen(line);
    if (u->shown == u->count && u->len + ll < sizeof u->msg) {
        memcpy(u->msg + u->len, line, ll + 1);
        u->len += ll;
        u->shown++;
    }
    u->count++;
}

static void scan_unused(struct unused *u, const fsi_pnode *n)
{
    for (int i = 0; i < n->n; i++) {
        const fsi_pnode *c = n->child[i];
        if (n->kind == PN_MAP && !c->used) {
            note_unused(u, n, c);
        } else {
            scan_unused(u, c);
        }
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

/* --- writing ------------------------------------------------------------------------------- */

static int emit_node(yaml_emitter_t *em, const fsi_pnode *n)
{
    yaml_event_t ev;
    if (n->kind == PN_SCALAR) {
        const char *s = n->value ? n->value : "";
        return yaml_scalar_event_initialize(&ev, NULL, NULL, (yaml_char_t *)s, (int)strlen(s), 1, 1,
                                            n->plain ? YAML_ANY_SCALAR_STYLE
                                                     : YAML_DOUBLE_QUOTED_SCALAR_STYLE) &&
               yaml_emitter_emit(em, &ev);
    }
    if (n->kind == PN_SEQ) {
        int flow = 1; /* [1, 2, 3] for lists of scalars, block otherwise */
        for (int i = 0; i < n->n; i++) {
            flow = flow && n->child[i]->kind == PN_SCALAR;
        }
        if (!yaml_sequence_start_event_initialize(
                &ev, NULL, NULL, 1, flow ? YAML_FLOW_SEQUENCE_STYLE : YAML_BLOCK_SEQUENCE_STYLE) ||
            !yaml_emitter_emit(em, &ev)) {
            return 0;
        }
        for (int i = 0; i < n->n; i++) {
            if (!emit_node(em, n->child[i])) {
                return 0;
            }
        }
        return yaml_sequence_end_event_initialize(&ev) && yaml_emitter_emit(em, &ev);
    }
    if (!yaml_mapping_start_event_initialize(&ev, NULL, NULL, 1, YAML_BLOCK_MAPPING_STYLE) ||
        !yaml_emitter_emit(em, &ev)) {
        return 0;
    }
    for (int i = 0; i < n->n; i++) {
        const fsi_pnode *c = n->child[i];
        if (!yaml_scalar_event_initialize(&ev, NULL, NULL, (yaml_char_t *)c->key,
                                          (int)strlen(c->key), 1, 1, YAML_ANY_SCALAR_STYLE) ||
            !yaml_emitter_emit(em, &ev) || !emit_node(em, c)) {
            return 0;
        }
    }
    return yaml_mapping_end_event_initialize(&ev) && yaml_emitter_emit(em, &ev);
}

static int emit_all(yaml_emitter_t *em, const fsi_pnode *root)
{
    yaml_event_t ev;
    return yaml_stream_start_event_initialize(&ev, YAML_UTF8_ENCODING) &&
           yaml_emitter_emit(em, &ev) &&
           yaml_document_start_event_initialize(&ev, NULL, NULL, NULL, 1) &&
           yaml_emitter_emit(em, &ev) && emit_node(em, root) &&
           yaml_document_end_event_initialize(&ev, 1) && yaml_emitter_emit(em, &ev) &&
           yaml_stream_end_event_initialize(&ev) && yaml_emitter_emit(em, &ev);
}

fsi_err fsi_params_write(const fsi_params *p, const char *path)
{
    FSI_CHECK(p && path, FSI_ERR_ARG, "fsi_params_write: NULL argument");
    FILE *f = fopen(path, "w");
    FSI_CHECK(f, FSI_ERR_IO, "cannot open '%s' for writing: %s", path, strerror(errno));
    yaml_emitter_t em;
    if (!yaml_emitter_initialize(&em)) {
        fclose(f);
        FSI_CHECK(0, FSI_ERR_MEM, "cannot initialise the YAML emitter");
    }
    if (!strpbrk(p->file, "\r\n")) {
        fprintf(f, "# resolved deck: %s with --set overrides and defaults applied\n", p->file);
    }
    yaml_emitter_set_output_file(&em, f);
    yaml_emitter_set_unicode(&em, 1);
    yaml_emitter_set_indent(&em, 2);
    yaml_emitter_set_width(&em, -1);
    const int ok = emit_all(&em, p->root);
    const char *problem = em.problem;
    yaml_emitter_delete(&em);
    const int bad = ferror(f);
    const int closed = fclose(f) == 0;
    FSI_CHECK(ok, FSI_ERR_IO, "cannot write '%s': %s", path,
              problem ? problem : "YAML emitter failure");
    FSI_CHECK(!bad && closed, FSI_ERR_IO, "cannot write '%s': %s", path, strerror(errno));
    return FSI_OK;
}
