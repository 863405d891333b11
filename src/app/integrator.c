/* SPDX-License-Identifier: MIT
 * app/integrator.c - the integrator table and the deck rules it answers. */
#include "app/integrator.h"

extern const struct fsi_integrator_ops fsi_integrator_leapfrog, fsi_integrator_erk,
    fsi_integrator_mri;

const struct fsi_integrator_ops *const fsi_integrators[] = {
    [FSI_INT_LEAPFROG] = &fsi_integrator_leapfrog,
    [FSI_INT_ARKODE_ERK] = &fsi_integrator_erk,
    [FSI_INT_ARKODE_MRI] = &fsi_integrator_mri,
    NULL,
};

fsi_err fsi_integrator_admits_body(const struct fsi_case *c, fsi_params *p, const fsi_pnode *sol,
                                   const struct fsi_body *b)
{
    const struct fsi_integrator_ops *in = fsi_integrators[c->solver.integrator];
    const int memory = b->ops->memory ? b->ops->memory(b) : FSI_MEM_NONE;
    /* a body with a state of its own beside x and v (a fluid's density, a UL solid's stress) */
    FSI_CALL(fsi_params_require(p, sol, "integrator",
                                memory != FSI_MEM_STATE || in->memory >= FSI_MEM_STATE,
                                "%s integrates TLSPH bodies only (forces of positions and "
                                "velocities alone); '%s' is not one",
                                in->name, b->name));
    /* trial stages would commit history (bonds, plastic strain) at states the integrator may
     * reject */
    FSI_CALL(fsi_params_require(p, sol, "integrator",
                                memory != FSI_MEM_HISTORY || in->memory >= FSI_MEM_HISTORY,
                                "%s cannot integrate body '%s' (fracture or j2 plasticity update "
                                "history at every stage); use leapfrog",
                                in->name, b->name));
    return FSI_OK;
}

fsi_err fsi_integrator_admits_ranks(const struct fsi_case *c, fsi_params *p)
{
    const fsi_pnode *sol = fsi_pnode_child(fsi_params_root(p), "solver");
    return fsi_params_require(p, sol, "integrator",
                              fsi_integrators[c->solver.integrator]->several_ranks,
                              "runs on several ranks need the leapfrog integrator");
}
