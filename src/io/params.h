/* SPDX-License-Identifier: MIT
 * io/params.h - YAML input deck, schema by use. The deck is parsed (libyaml) into a tree of
 * mappings, sequences and scalars that remember their file, line and column (1-based). The
 * application reads it with typed getters; each read marks the key used, optional getters insert
 * their default into the tree, and fsi_params_check_unused then reports every key nobody read.
 * fsi_params_write echoes the resolved deck (file + --set overrides + defaults).
 *
 * Every deck error is FSI_ERR_CONFIG and its message starts with "<file>:<line>:<col>: ", then
 * names the full key path ("bodies[1].material.E"). Nodes made by fsi_params_set carry the file
 * name "--set", the ordinal of the assignment as line (1 = first --set) and the column of the text
 * inside the assignment. Scalars are kept as text; the getters interpret them. Pointers returned
 * are borrowed from @p p and stay valid until fsi_params_destroy (or until fsi_params_set replaces
 * the node). */
#ifndef FSI_PARAMS_H
#define FSI_PARAMS_H
#include <stdbool.h>

#include "core/err.h"

typedef struct fsi_params fsi_params; /* opaque: the parsed tree + file name */
typedef struct fsi_pnode fsi_pnode;   /* opaque: mapping, sequence or scalar with its location */

/* --- lifecycle --------------------------------------------------------------------------- */

/** Parse the single-document YAML deck at @p path; its top level must be a mapping. Missing or
 *  unreadable file: FSI_ERR_IO; syntax, duplicate key, alias or more than one document:
 *  FSI_ERR_CONFIG. */
fsi_err fsi_params_load(const char *path, fsi_params **out);
/** As fsi_params_load, from the NUL-terminated @p text; @p name stands for the file in messages. */
fsi_err fsi_params_load_string(const char *name, const char *text, fsi_params **out);
/** Free the tree; NULL-safe; sets *p = NULL. */
void fsi_params_destroy(fsi_params **p);
/** Apply one command-line override "a.b.c=value". The value is a YAML scalar or flow collection
 *  ("[1, 2, 3]", "{E: 1e9}"); missing intermediate mappings are created; a numeric segment indexes
 *  a sequence ("bodies.0.material.E=3"; index == length appends). Errors (FSI_ERR_CONFIG) start
 *  with "--set <assignment>: ". */
fsi_err fsi_params_set(fsi_params *p, const char *assignment);
/** The top-level mapping. */
const fsi_pnode *fsi_params_root(const fsi_params *p);
/** The file name given to load (or the name given to load_string). */
const char *fsi_params_file(const fsi_params *p);

/* --- navigation (borrowed, NULL-safe) ------------------------------------------------------ */

/** The value under @p key of mapping @p map, marked used; NULL if absent or @p map is no mapping.
 */
const fsi_pnode *fsi_pnode_child(const fsi_pnode *map, const char *key);
int fsi_pnode_is_map(const fsi_pnode *n);
int fsi_pnode_is_seq(const fsi_pnode *n);
int fsi_pnode_is_scalar(const fsi_pnode *n);
/** Number of elements of a sequence (0 for other nodes). */
int fsi_pnode_seq_len(const fsi_pnode *n);
/** Element @p i of a sequence, or NULL. */
const fsi_pnode *fsi_pnode_seq_at(const fsi_pnode *n, int i);
/** Number of keys of a mapping (0 for other nodes). Iteration (map_key, map_value) does not mark
 *  keys used. */
int fsi_pnode_map_len(const fsi_pnode *n);
const char *fsi_pnode_map_key(const fsi_pnode *n, int i);
const fsi_pnode *fsi_pnode_map_value(const fsi_pnode *n, int i);
/** Text of a scalar (NULL for collections); an empty or '~' value is returned as written. */
const char *fsi_pnode_scalar(const fsi_pnode *n);
/** Full key path, "bodies[0].material.E"; "" for the top level. */
const char *fsi_pnode_path(const fsi_pnode *n);
/** Location of the value: file name ("--set" for overrides), line and column, 1-based. */
const char *fsi_pnode_file(const fsi_pnode *n);
int fsi_pnode_line(const fsi_pnode *n);
int fsi_pnode_col(const fsi_pnode *n);
/** Mark a mapping entry used without reading it (e.g. after iterating a user-named map). */
void fsi_pnode_mark_used(const fsi_pnode *n);
/** Mark @p n and everything below it used (a subtree the app hands on unread). */
void fsi_pnode_mark_tree_used(const fsi_pnode *n);

/* --- typed getters ------------------------------------------------------------------------
 * Required form: a missing key is an error located at @p map. The _opt form returns @p def when
 * the key is absent and inserts the default into the tree (marked used, located at @p map) so that
 * fsi_params_write shows it; a present key is checked as strictly as in the required form.
 *
 * A misspelt required key ("youngs:" for "young") is reported as the typo it is, once that is
 * known: when a required key is missing and an unread entry of the same mapping is close to it
 * (the did-you-mean rule of fsi_params_check_unused), that entry stands in for the key - the
 * getter returns its value, and fsi_pnode_child(map, key) returns it too - so that the reading
 * goes on and declares the mapping's other keys. The deck still fails: fsi_params_check_unused
 * reports the entry as "unknown key '...youngs' (did you mean 'young'?)" at the typo's location;
 * if the entry is read under its own name after all (it was a key, not a typo), that read fails
 * with "missing required key '...young'"; and any other deck error raised while a stand-in is in
 * use reports that missing key instead, as the reading would have without the stand-in. So a
 * reader must call fsi_params_check_unused before it trusts what it read. */

/** Finite real number (strtod syntax: 2e11, 2.0E+11, -1, .5); nan/inf rejected. */
fsi_err fsi_params_real(const fsi_params *p, const fsi_pnode *map, const char *key, double *v);
/** As fsi_params_real; a non-finite @p def is returned but not inserted. */
fsi_err fsi_params_real_opt(fsi_params *p, const fsi_pnode *map, const char *key, double def,
                            double *v);
/** Integer within int range; "1e6" and "2.0" are accepted, "2.5" is not. */
fsi_err fsi_params_int(const fsi_params *p, const fsi_pnode *map, const char *key, int *v);
fsi_err fsi_params_int_opt(fsi_params *p, const fsi_pnode *map, const char *key, int def, int *v);
/** Boolean: true/false, yes/no, on/off (any letter case). */
fsi_err fsi_params_bool(const fsi_params *p, const fsi_pnode *map, const char *key, bool *v);
fsi_err fsi_params_bool_opt(fsi_params *p, const fsi_pnode *map, const char *key, bool def,
                            bool *v);
/** Any scalar, as text (borrowed from @p p). */
fsi_err fsi_params_string(const fsi_params *p, const fsi_pnode *map, const char *key,
                          const char **v);
/** As fsi_params_string; a NULL @p def is returned but not inserted. */
fsi_err fsi_params_string_opt(fsi_params *p, const fsi_pnode *map, const char *key, const char *def,
                              const char **v);
/** One of names[0..n) (exact match); *v is its index. The error lists the allowed names. */
fsi_err fsi_params_enum(const fsi_params *p, const fsi_pnode *map, const char *key,
                        const char *const *names, int n, int *v);
/** As fsi_params_enum; @p def is an index into @p names. */
fsi_err fsi_params_enum_opt(fsi_params *p, const fsi_pnode *map, const char *key,
                            const char *const *names, int n, int def, int *v);
/** Sequence of exactly @p n finite numbers into v[0..n). */
fsi_err fsi_params_vec(const fsi_params *p, const fsi_pnode *map, const char *key, int n,
                       double *v);
/** As fsi_params_vec; def[0..n) when absent. */
fsi_err fsi_params_vec_opt(fsi_params *p, const fsi_pnode *map, const char *key, int n,
                           const double *def, double *v);
/** Sequence of at most @p nmax finite numbers into v; *n is its length (may be 0). */
fsi_err fsi_params_realseq(const fsi_params *p, const fsi_pnode *map, const char *key, int nmax,
                           double *v, int *n);
/** As fsi_params_realseq; def[0..ndef) when absent (ndef <= nmax). */
fsi_err fsi_params_realseq_opt(fsi_params *p, const fsi_pnode *map, const char *key, int nmax,
                               int ndef, const double *def, double *v, int *n);
/** Required mapping under @p key (a section). */
fsi_err fsi_params_map(const fsi_params *p, const fsi_pnode *map, const char *key,
                       const fsi_pnode **out);
/** Optional section: when absent an empty mapping is inserted (so *out is never NULL and the
 *  defaults read from it appear in the written deck). */
fsi_err fsi_params_map_opt(fsi_params *p, const fsi_pnode *map, const char *key,
                           const fsi_pnode **out);
/** Required sequence under @p key (e.g. bodies). */
fsi_err fsi_params_seq(const fsi_params *p, const fsi_pnode *map, const char *key,
                       const fsi_pnode **out);
/** Optional sequence: when absent an empty sequence is inserted; *out is never NULL. */
fsi_err fsi_params_seq_opt(fsi_params *p, const fsi_pnode *map, const char *key,
                           const fsi_pnode **out);

/** A check located at @p key of @p map (at @p map itself if the key is absent or NULL): when
 *  @p cond is false, fails with "<file>:<l>:<c>: key '<path>': <fmt...>". Does not mark used. */
fsi_err fsi_params_require(const fsi_params *p, const fsi_pnode *map, const char *key, int cond,
                           const char *fmt, ...) __attribute__((format(printf, 5, 6)));
/** After everything is read: one FSI_ERR_CONFIG listing every key never read, one per line
 *  ("<file>:<l>:<c>: unknown key 'solver.dtt' (did you mean 'dt'?)"), in document order. */
fsi_err fsi_params_check_unused(const fsi_params *p);
/** Write the resolved tree as YAML to @p path (FSI_ERR_IO on failure); it re-loads equal. */
fsi_err fsi_params_write(const fsi_params *p, const char *path);

#endif /* FSI_PARAMS_H */
