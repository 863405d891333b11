/* SPDX-License-Identifier: MIT
 * solid_fe/fe.h - explicit, total-Lagrangian finite elements in 2D plane strain (docs/fe.md).
 *
 * A model is a mesh of elements over nodes. The NODES are a caller-owned particle set (so that
 * the driver's generic loops, halo, probes and snapshots see one more solid): fsi_fe_create adds
 * one particle per used mesh node, with x = X (the reference), v = 0, m = the lumped mass and
 * gid = the mesh's node tag, and registers the fields below. The ELEMENTS live in the model:
 *
 *   FSI_FE_QUAD4  4-node plane-strain quadrilateral, one integration point at the centre with
 *                 physical hourglass stabilisation in the element's co-rotated frame
 *                 (Belytschko-Bindeman): the hourglass stiffness is the incompatible-mode (QM6)
 *                 element's on its hourglass modes, computed once per element, so the element is
 *                 exact in pure bending for rectangles and free of volumetric locking;
 *   FSI_FE_TRI3   3-node constant-strain triangle (for mesher output; stiff in bending);
 *   FSI_FE_BEAM2  2-node co-rotational Euler-Bernoulli beam standing for a plate of thickness h
 *                 in plane strain (unit depth: A = h, I = h^3/12), with rotations as nodal
 *                 degrees of freedom and a rotational inertia per node; its section is
 *                 integrated through the thickness with the plane-strain fibre of
 *                 materials/material.h (sigma_yy = 0, eps_zz = 0: E/(1 - nu^2) when elastic).
 *
 * The internal force of a continuum element is the integral of B^T P over its reference area,
 * P = P(F) from materials/material.h. Lumped (row-sum) masses; the same kick-drift-kick leapfrog
 * as TLSPH, here as fsi_fe_kick / fsi_fe_drift (rotations included). A step:
 *   kick(h/2) -> drift(h) -> [caller: fext, moment] -> compute_forces -> compute_accel -> kick(h/2)
 * Units SI; forces, masses and energies per unit depth (N/m, kg/m, J/m), moments N m/m.
 * 2D only: 3D meshes (hexahedra, tetrahedra) are refused. One rank: the model is not split over
 * ranks (the app keeps an FE body whole). Pointers are borrowed unless noted. */
#ifndef FSI_FE_H
#define FSI_FE_H
#include <stdbool.h>
#include <stddef.h>
#include <stdint.h>

#include "core/err.h"
#include "core/fields.h"
#include "core/state.h"
#include "core/types.h"
#include "materials/material.h"

struct fsi_particles;

/* ---- meshes ---------------------------------------------------------------------------------- */

enum fsi_fe_etype {
    FSI_FE_POINT = 0, /* a node marker (Gmsh type 15): names nodes, no stiffness */
    FSI_FE_LINE2 = 1, /* 2-node line (Gmsh 1): a beam, or a boundary marker of a 2D mesh */
    FSI_FE_TRI3 = 2,  /* 3-node triangle (Gmsh 2) */
    FSI_FE_QUAD4 = 3, /* 4-node quadrilateral (Gmsh 3) */
    FSI_FE_NTYPES
};
#define FSI_FE_BEAM2 FSI_FE_LINE2 /* a line element of a mesh whose top dimension is 1 */
#define FSI_FE_MAXNODES 4         /* nodes per element, at most */
#define FSI_FE_NAME 64

/* A geometric entity (Gmsh's points, curves, surfaces) and the physical groups it belongs to. */
struct fsi_fe_entity {
    int dim, tag;
    int n_phys;
    int *phys; /* indices into mesh->groups */
};

/* A physical group: a name for the elements of its entities. */
struct fsi_fe_group {
    char name[FSI_FE_NAME];
    int dim, tag;
};

/* A mesh in the reference configuration (plain data; fsi_fe_mesh_free releases the arrays). */
struct fsi_fe_mesh {
    char source[256]; /* the file name, or "rectangle" / "segment", for messages */
    fsi_idx n_nodes;
    fsi_real *X;       /* reference positions, 2 per node [m] */
    int64_t *node_tag; /* the file's node tags (structured: 1..n) */
    fsi_idx n_elems;
    int *type;          /* enum fsi_fe_etype */
    fsi_idx *conn;      /* FSI_FE_MAXNODES per element, mesh node indices (unused slots -1) */
    int *entity;        /* index into entities */
    int64_t *elem_tag;  /* the file's element tags */
    int64_t *elem_line; /* line of the element in an ASCII file, byte offset in a binary one
                         * (0: structured) */
    bool binary;        /* elem_line holds byte offsets */
    int n_entities;
    struct fsi_fe_entity *entities;
    int n_groups;
    struct fsi_fe_group *groups;
};

/** Read a Gmsh MSH 4.1 file (ASCII or binary; sections $MeshFormat, $PhysicalNames, $Entities,
 *  $Nodes, $Elements, others skipped) into @p m. Element types 1, 2, 3, 15; 3D types (4 tet,
 *  5 hex, ...) and higher-order types are refused. FSI_ERR_IO (unreadable, truncated) or
 *  FSI_ERR_CONFIG (content) with "file:line: what" (binary: "file: byte N: what"). */
fsi_err fsi_fe_mesh_read_msh(const char *path, struct fsi_fe_mesh *m);
/** The rectangle [x0, x0 + size] as nx x ny quadrilaterals (@p type FSI_FE_QUAD4) or 2 nx ny
 *  triangles (FSI_FE_TRI3, each cell cut along the diagonal from its lower-left corner);
 *  physical groups "body" (2D) and the boundary lines "bottom", "right", "top", "left". Nodes
 *  x fastest, tags from 1. */
fsi_err fsi_fe_mesh_rectangle(const fsi_real x0[2], const fsi_real size[2], int nx, int ny,
                              int type, struct fsi_fe_mesh *m);
/** The segment a -> b as @p n line elements (beams); groups "body" (1D) and the end points
 *  "start" and "end" (point elements). */
fsi_err fsi_fe_mesh_segment(const fsi_real a[2], const fsi_real b[2], int n, struct fsi_fe_mesh *m);
void fsi_fe_mesh_free(struct fsi_fe_mesh *m); /**< NULL-safe; zeroes @p m. */
/** Top element dimension of the mesh (2: continuum, 1: beams; 0 if it has no elements). */
int fsi_fe_mesh_dim(const struct fsi_fe_mesh *m);
/** Check the elements of the top dimension: node indices in range, no repeated node, no zero
 *  length or area, every corner Jacobian of the same sign as the mesh's (a mesh numbered
 *  clockwise throughout is renumbered counter-clockwise: @p m is modified then). FSI_ERR_CONFIG
 *  naming the source, line and element tag of the first bad element. */
fsi_err fsi_fe_mesh_check(struct fsi_fe_mesh *m);

/* Mesh quality of the continuum elements (beams: aspect is length / thickness, not here). */
struct fsi_fe_quality {
    fsi_real max_aspect;          /* longest / shortest edge, largest over the elements */
    fsi_idx worst_aspect;         /* its element (mesh index) */
    fsi_real min_jacobian;        /* smallest corner Jacobian det(dX/dxi) [m^2] (quad: at the
                                   * corners; triangle: 2 x area), scaled nowhere */
    fsi_real min_scaled_jacobian; /* smallest corner det / (product of the two edge lengths),
                                   * in [-1, 1]: 1 for a rectangle, sin(angle) at a corner */
    fsi_idx worst_jacobian;       /* the element of min_scaled_jacobian */
    fsi_real min_area;            /* smallest element area [m^2] */
};
/** Quality report of the top-dimension elements of @p m (2D meshes). */
fsi_err fsi_fe_mesh_quality(const struct fsi_fe_mesh *m, struct fsi_fe_quality *q);

/* ---- the model ------------------------------------------------------------------------------- */

struct fsi_fe_params {
    struct fsi_material mat;    /* initialised material (density, moduli, plasticity) */
    fsi_real thickness;         /* beams: plate thickness h [m] (> 0); unused by continua */
    int n_fibres;               /* beams, J2: fibres through h, Gauss-Lobatto on each half
                                 * (odd, 5..31; 0: 11) */
    fsi_real rot_inertia_scale; /* beams: rotational inertia = scale * rho I L / 2 per element
                                 * end (>= 1; 0: 1, the physical value) */
    fsi_real rayleigh_alpha;    /* mass-proportional damping C = alpha M [1/s] (0: off) */
    fsi_real rayleigh_beta;     /* stiffness-proportional damping C = beta K [s] (0: off) */
};

enum fsi_fe_dof { FSI_FE_DOF_X = 1, FSI_FE_DOF_Y = 2, FSI_FE_DOF_ROT = 4 };
enum fsi_fe_bc {
    FSI_FE_BC_FREE = 0, /* remove the node's constraints */
    FSI_FE_BC_CLAMPED,  /* u = 0 and (beams) rotation = 0 */
    FSI_FE_BC_PINNED,   /* u = 0, rotation free */
    FSI_FE_BC_ROLLER,   /* u . n = 0 (n: the given normal) */
    FSI_FE_BC_SYMMETRY, /* u . n = 0 and (beams) rotation = 0: a mirror plane with normal n */
};

/* Boundary faces: the edges of continuum elements on the boundary (counted once), and both
 * sides of every beam (side +1: the side of the beam's left normal (-t_y, t_x), t = node 0 ->
 * node 1 of the element; -1 the other). node[0] -> node[1] runs so that the outward normal is on
 * its right, (dy, -dx) / length. */
struct fsi_fe_face {
    fsi_idx node[2];
    fsi_idx elem; /* model element */
    int side;     /* continuum: local edge k (nodes k, k+1); beams: +1 or -1 */
};

/* A cell (per-element) output field, n_elems * ncomp values. */
struct fsi_fe_cell_field {
    const char *name;
    int ncomp;
    const char *unit;
    const fsi_real *data;
};

/* A block of elements of one type, in the model's element order. */
struct fsi_fe_block {
    int type; /* FSI_FE_QUAD4, FSI_FE_TRI3 or FSI_FE_BEAM2 */
    int nodes_per_elem;
    fsi_idx first, n;    /* elements first .. first + n - 1 */
    const fsi_idx *conn; /* n * nodes_per_elem node (particle) indices */
};

struct fsi_fe_energy {
    fsi_real kinetic;    /* 1/2 m v^2 + 1/2 J omega^2 [J/m] */
    fsi_real rotational; /* its rotational part */
    fsi_real strain;     /* stored elastic energy, hourglass included */
    fsi_real hourglass;  /* its hourglass part */
    fsi_real plastic;    /* plastic dissipation so far: sum of S : dEp (beams sigma : deps_p) */
    fsi_real damping;    /* Rayleigh-damping dissipation so far */
};

struct fsi_fe_stats {
    fsi_idx n_bad;     /* elements with det F <= 0 (or a failed fibre) in the last force pass */
    fsi_idx first_bad; /* the first of them (-1 if none) */
};

typedef struct fsi_fe fsi_fe;

/** Build the model of the top-dimension elements of @p mesh (checked with fsi_fe_mesh_check;
 *  the mesh is read during the call only) on the empty particle set @p ps (dim 2; borrowed, must
 *  outlive the model): adds the used nodes, registers the fields, computes masses, rotational
 *  inertias, the element reference data and the faces. */
fsi_err fsi_fe_create(const struct fsi_fe_params *prm, struct fsi_fe_mesh *mesh,
                      struct fsi_particles *ps, fsi_fe **out);
void fsi_fe_destroy(fsi_fe **fe); /**< NULL-safe; sets *fe = NULL. */

/* --- constraints and loads (the mechanisms the app drives) --- */
/** Set the boundary condition @p bc on nodes @p nodes (particle indices); @p normal (ROLLER,
 *  SYMMETRY: the mirror plane's normal, normalised here) may be NULL otherwise. */
fsi_err fsi_fe_set_bc(fsi_fe *fe, fsi_idx n, const fsi_idx *nodes, int bc, const fsi_real *normal);
/** Add the degrees of freedom @p dofs (enum fsi_fe_dof, or-ed) to the fixed ones of @p nodes. */
fsi_err fsi_fe_fix_dofs(fsi_fe *fe, fsi_idx n, const fsi_idx *nodes, unsigned dofs);
/** Add a uniform pressure p[k] [Pa] on faces faces[k] to "fext" (and, for beams, the
 *  work-equivalent end moments -+ p L^2/12 to "moment"): follower (current geometry) or dead
 *  (reference geometry). A positive pressure pushes against the outward normal. */
void fsi_fe_add_pressure(fsi_fe *fe, fsi_idx n, const fsi_idx *faces, const fsi_real *p,
                         bool follower);
/** Add a force @p F [N/m] applied at parameter @p xi in [0, 1] of face @p f (0: node[0]) to the
 *  face nodes' "fext" with the linear weights (beams: and its moment about each node, the point
 *  lying h/2 off the axis, to "moment"), so that sums of force and moment are exact. */
void fsi_fe_face_add_force(fsi_fe *fe, fsi_idx f, fsi_real xi, const fsi_real F[2]);
/** Current position @p x, velocity @p v and outward unit normal @p n (each may be NULL) of the
 *  point at @p xi of face @p f (beams: on the surface, h/2 off the axis along each node's
 *  rotated director). */
void fsi_fe_face_point(const fsi_fe *fe, fsi_idx f, fsi_real xi, fsi_real x[2], fsi_real v[2],
                       fsi_real n[2]);
/** The model's boundary faces (*n of them). */
const struct fsi_fe_face *fsi_fe_faces(const fsi_fe *fe, fsi_idx *n);
/** Nodes (particle indices, sorted) of the elements of physical group @p name of the mesh the
 *  model was built from; *nodes is fsi_malloc'ed (fsi_free it). FSI_ERR_CONFIG if unknown. */
fsi_err fsi_fe_group_nodes(const fsi_fe *fe, const char *name, fsi_idx **nodes, fsi_idx *n);
/** Faces of group @p name: the boundary faces lying on its line elements (2D meshes), or both
 *  sides of its beams (1D meshes). *faces is fsi_malloc'ed. */
fsi_err fsi_fe_group_faces(const fsi_fe *fe, const char *name, fsi_idx **faces, fsi_idx *n);

/* --- stages --- */
/** Stage 1: element stresses and internal forces ("fint", beams "internal_moment") at the
 *  current x (and rotations), Rayleigh stiffness damping from the current v; commits the
 *  plastic history. FSI_ERR_NUMERIC naming the first element (tag) with det F <= 0. */
fsi_err fsi_fe_compute_forces(fsi_fe *fe);
/** Stage 2: accelerations a = (fext - fint - alpha m v) / m into "acceleration" (beams:
 *  (moment - internal_moment - alpha J omega) / J into "angular_acceleration"), the fixed dofs
 *  held (their reaction into "reaction", beams "reaction_moment"). "fext" and "moment" are the
 *  caller's: not cleared here. */
fsi_err fsi_fe_compute_accel(fsi_fe *fe);
/** v += h a, omega += h alpha, then the fixed dofs' velocities to zero; damping work added. */
void fsi_fe_kick(fsi_fe *fe, fsi_real h);
/** x += h v, rotation += h omega. */
void fsi_fe_drift(fsi_fe *fe, fsi_real h);
/** Output-only data: node "displacement" and the cell fields (stress at the element centre or
 *  section forces, re-evaluated on a copy of the history). */
fsi_err fsi_fe_compute_output(fsi_fe *fe);

/* --- time step, energy, bookkeeping --- */
/** Largest stable step [s]: cfl * min_e dt_e, dt_e = 2/omega_e (sqrt(1 + xi^2) - xi) with
 *  omega_e a bound of the element's highest frequency (current geometry, elastic moduli, the
 *  element's share of the lumped masses; beams: axial, bending and rotational terms) and xi the
 *  Rayleigh damping ratio there. */
fsi_real fsi_fe_stable_dt(const fsi_fe *fe, fsi_real cfl);
/** The same, and in *lim (NULL: not wanted) the element that sets it (lim->element = true). */
fsi_real fsi_fe_stable_dt_limit(const fsi_fe *fe, fsi_real cfl, struct fsi_dt_limit *lim);
/** Energies; strain as of the last compute_forces. */
void fsi_fe_compute_energy(const fsi_fe *fe, struct fsi_fe_energy *e);
const struct fsi_fe_stats *fsi_fe_get_stats(const fsi_fe *fe);
/** True if the model has rotational degrees of freedom (beams). */
bool fsi_fe_has_rotations(const fsi_fe *fe);
fsi_idx fsi_fe_n_elems(const fsi_fe *fe);
/** The element blocks (*n of them, at most 3: quadrilaterals, triangles, beams). */
const struct fsi_fe_block *fsi_fe_blocks(const fsi_fe *fe, int *n);
/** Mesh element tag of model element @p e (for messages and probes). */
int64_t fsi_fe_elem_tag(const fsi_fe *fe, fsi_idx e);
/** The cell output fields (*n of them; filled by fsi_fe_compute_output). */
const struct fsi_fe_cell_field *fsi_fe_cell_fields(const fsi_fe *fe, int *n);
/** Bytes held by the model (elements, faces, history, cell fields), not the node fields. */
size_t fsi_fe_bytes(const fsi_fe *fe);
/** List the state a checkpoint must hold beyond the node fields flagged FSI_F_RESTART
 *  (core/state.h): the plastic history of every integration point and fibre, the plastic work
 *  per element, the beams' section forces and the stiffness-damping forces (read before the next
 *  force pass), the strain, hourglass and damping energies. Names start with @p prefix; @p set is
 *  unused. One rank only (FSI_L_RANK items). */
fsi_err fsi_fe_state(fsi_fe *fe, const char *prefix, const char *set, struct fsi_state *s);

/* Node fields registered by fsi_fe_create (besides the core x, v, m, gid). */
#define FSI_FE_F_REF FSI_FLD_REF     /* X, 2, restart */
#define FSI_FE_F_ACC FSI_FLD_ACC     /* 2, restart */
#define FSI_FE_F_FEXT FSI_FLD_FEXT   /* external force [N/m], 2 (the caller's) */
#define FSI_FE_F_FINT "fint"         /* internal force (+ stiffness damping) [N/m], 2 */
#define FSI_FE_F_REACTION "reaction" /* force the fixed dofs take [N/m], 2 */
#define FSI_FE_F_DISP FSI_FLD_DISP   /* x - X, 2, output */
/* beams only */
#define FSI_FE_F_ROT "rotation"               /* nodal rotation from the reference [rad], restart */
#define FSI_FE_F_OMEGA "angular_velocity"     /* [rad/s], restart, output */
#define FSI_FE_F_ALPHA "angular_acceleration" /* [rad/s^2], restart */
#define FSI_FE_F_MOMENT "moment"              /* external moment [N m/m] (the caller's) */
#define FSI_FE_F_MINT "internal_moment"       /* [N m/m] */
#define FSI_FE_F_REACTION_M "reaction_moment" /* moment the fixed rotations take [N m/m] */
#define FSI_FE_F_JROT "rotational_inertia"    /* J [kg m^2/m] */

#endif /* FSI_FE_H */
