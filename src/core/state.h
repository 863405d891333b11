/* SPDX-License-Identifier: MIT
 * core/state.h - a module's private state beyond its particle fields, listed for checkpoints.
 *
 * A restart is exact only if everything a step reads is restored: the registered fields of every
 * particle set (io/checkpoint.h writes them all) and the arrays and counters a model keeps for
 * itself (TLSPH broken bonds, stress-point history, a fluid's re-sort counter, the coupling's
 * held force, ...). Each model lists the latter here as named arrays it owns; the checkpoint
 * writes them and, on restart, reads them back into the same memory, checking that the deck built
 * arrays of the same length. Items point into the model: list them again after anything that
 * reallocates. */
#ifndef FSI_STATE_H
#define FSI_STATE_H
#include <stddef.h>

#include "core/err.h"
#include "core/types.h"

#define FSI_STATE_NAME 64

/* Element types: the three particle-field types plus bytes (flags). */
enum fsi_state_type { FSI_S_REAL = 0, FSI_S_I32 = 1, FSI_S_I64 = 2, FSI_S_U8 = 3 };

/* How an item's values relate to the ranks, which decides how a restart on another rank count
 * (io/checkpoint.h) reads them. On the rank count that wrote the checkpoint every layout but
 * FSI_L_GATHER reads back this rank's own values. */
enum fsi_state_layout {
    FSI_L_RANK = 0,  /* this rank's own values: restart on the writer's rank count only (unless
                      * the item is empty on every rank) */
    FSI_L_SAME = 1,  /* the same values on every rank (run counters, schedules): rank 0's */
    FSI_L_SUM = 2,   /* per-rank partial sums (energies, counts): rank 0 takes the total of every
                      * writer rank, the others zero */
    FSI_L_MAX = 3,   /* per-rank maxima: every rank takes the largest */
    FSI_L_PARTICLE = 4, /* ncomp values per owned particle of set `set` (its checkpoint name), in
                         * owned order: moved to the particle's new owner by gid */
    FSI_L_DERIVED = 5,  /* rank-local, rebuilt by its model on another rank count (skipped
                         * there, and need not exist in the file: a one-rank run may not have
                         * it) */
    FSI_L_GATHER = 6,   /* a list of any length per rank: every restart reads every writer's
                         * values, concatenated, and hands them to restore(ctx, values, count) */
};

typedef fsi_err (*fsi_state_restore_fn)(void *ctx, const void *values, size_t count);

struct fsi_state_item {
    char name[FSI_STATE_NAME]; /* "<model>/<array>", unique within the list */
    int type;                  /* enum fsi_state_type */
    void *data;                /* count values, owned by the model */
    size_t count;
    int layout;                /* enum fsi_state_layout (FSI_L_RANK unless marked) */
    char set[FSI_STATE_NAME];  /* FSI_L_PARTICLE: the set's checkpoint name */
    int ncomp;                 /* FSI_L_PARTICLE: values per particle */
    fsi_state_restore_fn restore; /* FSI_L_GATHER */
    void *ctx;
};

struct fsi_state {
    int n, cap;
    struct fsi_state_item *items;
};

/** Append an item named "<prefix>/<name>" (@p count may be 0; @p data may then be NULL). */
fsi_err fsi_state_add(struct fsi_state *s, const char *prefix, const char *name, int type,
                      void *data, size_t count);
/** Mark the last item added: layout FSI_L_SAME, FSI_L_SUM, FSI_L_MAX or FSI_L_DERIVED. */
fsi_err fsi_state_mark(struct fsi_state *s, int layout);
/** Mark the last item added as @p ncomp values per owned particle of the set checkpointed as
 *  @p set (its count must be a multiple of @p ncomp). */
fsi_err fsi_state_mark_particles(struct fsi_state *s, const char *set, int ncomp);
/** Mark the last item added as a gathered list restored by @p restore(@p ctx, ...). */
fsi_err fsi_state_mark_gather(struct fsi_state *s, fsi_state_restore_fn restore, void *ctx);
/** Bytes of one element of @p type. */
size_t fsi_state_type_size(int type);
/** Free the list (not the arrays it points to); NULL-safe. */
void fsi_state_free(struct fsi_state *s);

#endif /* FSI_STATE_H */
