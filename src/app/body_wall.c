/* SPDX-License-Identifier: MIT
 * app/body_wall.c - fixed wall particles (dummy particles for the fluid, Adami et al. 2012): a
 * body the fluid takes as its wall set; not integrated, no probes. */
#include "app/deck_impl.h"

static fsi_err wall_read(struct fsi_case *c, fsi_params *p, const fsi_pnode *node,
                         struct fsi_body *b)
{
    b->rho0 = 1; /* set to the fluid's density when the fluid model is built */
    const struct fsi_deck_shells sh = {.allowed = false};
    return fsi_deck_geometry(c, p, node, b, &sh);
}

static fsi_err wall_restore_set(struct fsi_body *b, fsi_checkpoint *ck)
{
    /* on several ranks the wall set carries each rank's mirrors: rows as written */
    return fsi_checkpoint_get_set_moving(ck, b->name, b->ps);
}

const struct fsi_body_ops fsi_body_wall_ops = {
    .kind = "wall",
    .read = wall_read,
    .restore_set = wall_restore_set,
};
