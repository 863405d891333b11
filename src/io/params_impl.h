/* SPDX-License-Identifier: MIT
 * io/params_impl.h - internals of the deck reader (io/params.h), shared by its files only:
 *   params.c        the tree: nodes, lifecycle, navigation
 *   params_yaml.c   parsing a deck or a --set value (libyaml events) into the tree
 *   params_set.c    --set overrides
 *   params_get.c    typed getters, defaults and checks (fsi_params_require)
 *   params_diag.c   error locations and wording, did-you-mean, the unknown-key check
 *   params_write.c  the resolved deck (libyaml emitter)
 *
 * The tree keeps every scalar as text plus its style (plain or quoted), so that writing it back
 * with the libyaml emitter and loading it again gives the same tree. Each node knows the location
 * of its value and, for mapping entries, of its key; errors about a value point at the value,
 * "missing" errors at the enclosing mapping and "unknown key" errors at the key. The 'used' flag
 * lives on mapping entries and is set through const pointers (the tree is logically read-only
 * for the application; usage tracking is bookkeeping). */
#ifndef FSI_PARAMS_IMPL_H
#define FSI_PARAMS_IMPL_H
#include <stdarg.h>
#include <stddef.h>
#include <yaml.h>

#include "core/err.h"
#include "io/params.h"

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
    /* typo recovery (params_get.c need()): this unread entry stands in for the missing required
     * key taken_for of the same mapping, the taken_seq-th stand-in of the deck; refuted once the
     * entry is read under its own name (then it was no typo and taken_for is really missing) */
    char *taken_for;
    char *taken_what; /* what taken_for expected ("a number"), for its missing-key message */
    int taken_seq;
    int refuted;
};

struct fsi_params {
    char *file;
    fsi_pnode *root;
    int nset;   /* --set calls so far (their ordinal is the line of their nodes) */
    int ntaken; /* typo stand-ins so far */
};

/* --- params.c: memory and the tree --------------------------------------------------------- */

char *prm_dup_n(const char *s, size_t n);
char *prm_dup(const char *s);
/** Grow an array to hold @p need elements; returns the (possibly moved) array or NULL. */
void *prm_grow(void *arr, int *cap, int need, size_t size);
/** New empty scalar node appended to @p parent (a mapping if @p key, else a sequence; NULL for a
 *  root). Its value location starts equal to the key location. NULL when out of memory. */
fsi_pnode *prm_node_add(fsi_pnode *parent, const char *key, const char *file, int line, int col);
void prm_node_free(fsi_pnode *n);
/** The entry @p key of mapping @p map (not marked used), or NULL. */
fsi_pnode *prm_find_key(const fsi_pnode *map, const char *key);
/** Replace the value of @p dst by the detached tree @p src (freed). Key and path of dst stay. */
fsi_err prm_node_move(fsi_pnode *dst, fsi_pnode *src);
/** The entry of @p map standing in for its missing key @p key (not refuted), or NULL. */
fsi_pnode *prm_find_taken(const fsi_pnode *map, const char *key);

/* --- params_yaml.c: parsing ---------------------------------------------------------------- */

struct prm_builder {
    yaml_parser_t y;
    const char *file; /* file name stored in the nodes */
    const char *text; /* input, for reader-error offsets */
    size_t len;
    const char *assign; /* the --set assignment being parsed, or NULL for a deck */
    int line0, col0;    /* --set: line of the nodes, column offset of the value */
    int block_root;     /* the top node is a block collection */
};

/** Run the parser of @p b (input set up by the caller) into @p root; *empty = 1 if the stream
 *  holds no document. */
fsi_err prm_parse_into(struct prm_builder *b, fsi_pnode *root, int *empty);

/* --- params_diag.c: messages --------------------------------------------------------------- */

/** "<map path>.<key>" (or "<key>" at the top level) into @p buf. */
void prm_keypath(char *buf, size_t sz, const fsi_pnode *map, const char *key);
/** "key 'a.b'" or "top level", for messages. */
const char *prm_label(const fsi_pnode *n, char *buf, size_t sz);
/** "a mapping", "a sequence", "an empty value" or the quoted (shortened) scalar. */
const char *prm_describe(const fsi_pnode *n, char *buf, size_t sz);
/** Record a deck error "<prefix><message>" (FSI_ERR_CONFIG) made at @p sfile:@p sline. */
fsi_err prm_report(const char *sfile, int sline, const char *func, const char *prefix,
                   const char *fmt, va_list ap);
/** Record the deck error "<file>:<line>:<col>: <message>" (FSI_ERR_CONFIG). */
fsi_err prm_perr(const char *sfile, int sline, const char *func, const char *file, int line,
                 int col, const char *fmt, ...) __attribute__((format(printf, 7, 8)));
/** Record the deck error "<file>:<line>:<col>: <message>" about node @p n (at its value) - or,
 *  while a typo stand-in is in use (params_get.c need()), the missing-key error of the first
 *  one instead: until the whole deck has been read the stand-in may have been wrong, and the
 *  error a reader without stand-ins would have stopped at comes first. */
fsi_err prm_nerr(const char *sfile, int sline, const char *func, const fsi_pnode *n,
                 const char *fmt, ...) __attribute__((format(printf, 5, 6)));
/** The error "missing required key '<path>' (expected <what>)" at mapping @p map (through
 *  prm_nerr's rule). */
fsi_err prm_missing(const char *sfile, int sline, const char *func, const fsi_pnode *map,
                    const char *key, const char *what);
/** The unread entry of @p map that is most likely a misspelling of its missing key @p key
 *  (the did-you-mean rule, as for unknown keys), or NULL. */
fsi_pnode *prm_typo_of(const fsi_pnode *map, const char *key);
/** Closest of names[0..n) to @p word within 2 edits (and fewer edits than the word has letters)
 *  and closer than *bestd (updated), else @p best: the did-you-mean rule. */
const char *prm_closest(const char *word, const char *const *names, int n, const char *best,
                        int *bestd);

/* A deck error at a location / at the value of node n; evaluates to FSI_ERR_CONFIG. */
#define PERR(file, line, col, ...)                                                                 \
    prm_perr(__FILE__, __LINE__, __func__, (file), (line), (col), __VA_ARGS__)
#define NERR(n, ...) prm_nerr(__FILE__, __LINE__, __func__, (n), __VA_ARGS__)

#endif /* FSI_PARAMS_IMPL_H */
