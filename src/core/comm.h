/* SPDX-License-Identifier: MIT
 * core/comm.h - the MPI calls of the modules, checked. Outside core/ (and io/, which keeps its
 * parallel-HDF5 and MPI-IO set-up) no module calls MPI itself: reductions, gathers and
 * all-to-all exchanges go through these wrappers, which turn a failing return code into
 * FSI_ERR_MPI with MPI's own wording ("MPI_Allreduce failed: MPI_ERR_COMM: invalid
 * communicator") and the caller's traceback frame from FSI_CALL.
 *
 * Error handler: MPI's default on MPI_COMM_WORLD is MPI_ERRORS_ARE_FATAL, under which a failing
 * call aborts the job before it returns and no return code is ever seen. The program sets
 * MPI_ERRORS_RETURN once, right after MPI_Init, on MPI_COMM_WORLD (fsi_comm_return_errors;
 * the one place is app/main.c): communicators duplicated from it later (halo plans, snapshot and
 * checkpoint files) inherit it. The wrappers check the codes either way.
 *
 * Every reduction is in place over @p comm and collective; counts are element counts. */
#ifndef FSI_COMM_H
#define FSI_COMM_H
#include <mpi.h>
#include <stdbool.h>
#include <stdint.h>

#include "core/err.h"
#include "core/types.h"

/** MPI_Init, then MPI_ERRORS_RETURN on MPI_COMM_WORLD (the program's start: app/main.c). */
fsi_err fsi_comm_init(int *argc, char ***argv);
/** MPI_Finalize (the program's end). */
void fsi_comm_finalize(void);
/** MPI is initialised and not finalised (library code run without MPI_Init stays serial). */
bool fsi_comm_active(void);

/** Make MPI calls on @p comm return error codes (MPI_ERRORS_RETURN) instead of aborting. */
fsi_err fsi_comm_return_errors(MPI_Comm comm);

/** This rank's number / the number of ranks of @p comm. */
fsi_err fsi_comm_rank(MPI_Comm comm, int *rank);
fsi_err fsi_comm_size(MPI_Comm comm, int *size);

/* --- reductions in place: buf[0..n) becomes the sum / minimum / maximum over the ranks ------ */

fsi_err fsi_comm_sum_real(MPI_Comm comm, fsi_real *buf, int n);
fsi_err fsi_comm_min_real(MPI_Comm comm, fsi_real *buf, int n);
fsi_err fsi_comm_max_real(MPI_Comm comm, fsi_real *buf, int n);
fsi_err fsi_comm_sum_idx(MPI_Comm comm, fsi_idx *buf, int n);
fsi_err fsi_comm_sum_i64(MPI_Comm comm, int64_t *buf, int n);
fsi_err fsi_comm_min_i64(MPI_Comm comm, int64_t *buf, int n);
fsi_err fsi_comm_max_int(MPI_Comm comm, int *buf, int n);
/** Logical and / or of the flags buf[0..n) (0 false, else true; the result is 0 or 1). */
fsi_err fsi_comm_and_int(MPI_Comm comm, int *buf, int n);
fsi_err fsi_comm_or_int(MPI_Comm comm, int *buf, int n);
/** Any other reduction: MPI_Allreduce of @p n elements of @p type with @p op from @p send (or
 *  MPI_IN_PLACE) into @p recv. */
fsi_err fsi_comm_allreduce(MPI_Comm comm, const void *send, void *recv, int n, MPI_Datatype type,
                           MPI_Op op);

/* --- exchanges ------------------------------------------------------------------------------ */

/** Every rank's @p n reals @p mine, in rank order, into all[0 .. n * size). */
fsi_err fsi_comm_allgather_real(MPI_Comm comm, const fsi_real *mine, int n, fsi_real *all);
/** One int to each rank: send[q] goes to rank q, recv[q] comes from it ([size] each). */
fsi_err fsi_comm_alltoall_int(MPI_Comm comm, const int *send, int *recv);
/** Reals to each rank: scount[q] from send + sdispl[q] to rank q, rcount[q] from rank q into
 *  recv + rdispl[q] (MPI_Alltoallv; the arrays are [size]). */
fsi_err fsi_comm_alltoallv_real(MPI_Comm comm, const fsi_real *send, const int *scount,
                                const int *sdispl, fsi_real *recv, const int *rcount,
                                const int *rdispl);
/** @p n elements of @p type at @p buf from rank @p root to every rank. */
fsi_err fsi_comm_bcast(MPI_Comm comm, void *buf, int n, MPI_Datatype type, int root);
/** Wait until every rank of @p comm got here. */
fsi_err fsi_comm_barrier(MPI_Comm comm);

#endif /* FSI_COMM_H */
