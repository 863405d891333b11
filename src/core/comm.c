/* SPDX-License-Identifier: MIT
 * core/comm.c - checked MPI calls (comm.h). */
#include "core/comm.h"

_Static_assert(sizeof(fsi_real) == sizeof(double), "fsi_real travels as MPI_DOUBLE");
_Static_assert(sizeof(fsi_idx) == sizeof(int32_t), "fsi_idx travels as MPI_INT32_T");

/* Record "<call> failed: <MPI's message>" for a return code other than MPI_SUCCESS. */
static fsi_err mpi_failed(int rc, const char *call, int line, const char *func)
{
    char text[MPI_MAX_ERROR_STRING] = "";
    int len = 0;
    if (MPI_Error_string(rc, text, &len) != MPI_SUCCESS) {
        len = 0;
    }
    text[len < MPI_MAX_ERROR_STRING ? len : MPI_MAX_ERROR_STRING - 1] = '\0';
    fsi_err_set(FSI_ERR_MPI, __FILE__, line, func, "%s failed (error code %d): %s", call, rc,
                len > 0 ? text : "unknown MPI error");
    return FSI_ERR_MPI;
}

/* Evaluate the MPI call @p expr; on failure record its name and MPI's message and return. */
#define COMM_CHECK(name, expr)                                                                     \
    do {                                                                                           \
        const int comm_rc_ = (expr);                                                               \
        if (comm_rc_ != MPI_SUCCESS) {                                                             \
            return mpi_failed(comm_rc_, (name), __LINE__, __func__);                               \
        }                                                                                          \
    } while (0)

fsi_err fsi_comm_return_errors(MPI_Comm comm)
{
    COMM_CHECK("MPI_Comm_set_errhandler", MPI_Comm_set_errhandler(comm, MPI_ERRORS_RETURN));
    return FSI_OK;
}

fsi_err fsi_comm_rank(MPI_Comm comm, int *rank)
{
    FSI_CHECK(rank, FSI_ERR_ARG, "NULL rank");
    COMM_CHECK("MPI_Comm_rank", MPI_Comm_rank(comm, rank));
    return FSI_OK;
}

fsi_err fsi_comm_size(MPI_Comm comm, int *size)
{
    FSI_CHECK(size, FSI_ERR_ARG, "NULL size");
    COMM_CHECK("MPI_Comm_size", MPI_Comm_size(comm, size));
    return FSI_OK;
}

fsi_err fsi_comm_allreduce(MPI_Comm comm, const void *send, void *recv, int n, MPI_Datatype type,
                           MPI_Op op)
{
    FSI_CHECK(recv && n >= 0, FSI_ERR_ARG, "bad reduction arguments (n = %d)", n);
    COMM_CHECK("MPI_Allreduce", MPI_Allreduce(send, recv, n, type, op, comm));
    return FSI_OK;
}

fsi_err fsi_comm_sum_real(MPI_Comm comm, fsi_real *buf, int n)
{
    FSI_CALL(fsi_comm_allreduce(comm, MPI_IN_PLACE, buf, n, MPI_DOUBLE, MPI_SUM));
    return FSI_OK;
}

fsi_err fsi_comm_min_real(MPI_Comm comm, fsi_real *buf, int n)
{
    FSI_CALL(fsi_comm_allreduce(comm, MPI_IN_PLACE, buf, n, MPI_DOUBLE, MPI_MIN));
    return FSI_OK;
}

fsi_err fsi_comm_max_real(MPI_Comm comm, fsi_real *buf, int n)
{
    FSI_CALL(fsi_comm_allreduce(comm, MPI_IN_PLACE, buf, n, MPI_DOUBLE, MPI_MAX));
    return FSI_OK;
}

fsi_err fsi_comm_sum_idx(MPI_Comm comm, fsi_idx *buf, int n)
{
    FSI_CALL(fsi_comm_allreduce(comm, MPI_IN_PLACE, buf, n, MPI_INT32_T, MPI_SUM));
    return FSI_OK;
}

fsi_err fsi_comm_sum_i64(MPI_Comm comm, int64_t *buf, int n)
{
    FSI_CALL(fsi_comm_allreduce(comm, MPI_IN_PLACE, buf, n, MPI_INT64_T, MPI_SUM));
    return FSI_OK;
}

fsi_err fsi_comm_min_i64(MPI_Comm comm, int64_t *buf, int n)
{
    FSI_CALL(fsi_comm_allreduce(comm, MPI_IN_PLACE, buf, n, MPI_INT64_T, MPI_MIN));
    return FSI_OK;
}

fsi_err fsi_comm_max_int(MPI_Comm comm, int *buf, int n)
{
    FSI_CALL(fsi_comm_allreduce(comm, MPI_IN_PLACE, buf, n, MPI_INT, MPI_MAX));
    return FSI_OK;
}

fsi_err fsi_comm_and_int(MPI_Comm comm, int *buf, int n)
{
    FSI_CALL(fsi_comm_allreduce(comm, MPI_IN_PLACE, buf, n, MPI_INT, MPI_LAND));
    return FSI_OK;
}

fsi_err fsi_comm_or_int(MPI_Comm comm, int *buf, int n)
{
    FSI_CALL(fsi_comm_allreduce(comm, MPI_IN_PLACE, buf, n, MPI_INT, MPI_LOR));
    return FSI_OK;
}

fsi_err fsi_comm_allgather_real(MPI_Comm comm, const fsi_real *mine, int n, fsi_real *all)
{
    FSI_CHECK(mine && all && n >= 0, FSI_ERR_ARG, "bad gather arguments (n = %d)", n);
    COMM_CHECK("MPI_Allgather", MPI_Allgather(mine, n, MPI_DOUBLE, all, n, MPI_DOUBLE, comm));
    return FSI_OK;
}

fsi_err fsi_comm_alltoall_int(MPI_Comm comm, const int *send, int *recv)
{
    FSI_CHECK(send && recv, FSI_ERR_ARG, "NULL all-to-all buffer");
    COMM_CHECK("MPI_Alltoall", MPI_Alltoall(send, 1, MPI_INT, recv, 1, MPI_INT, comm));
    return FSI_OK;
}

fsi_err fsi_comm_alltoallv_real(MPI_Comm comm, const fsi_real *send, const int *scount,
                                const int *sdispl, fsi_real *recv, const int *rcount,
                                const int *rdispl)
{
    FSI_CHECK(scount && sdispl && rcount && rdispl, FSI_ERR_ARG, "NULL all-to-all counts");
    COMM_CHECK("MPI_Alltoallv", MPI_Alltoallv(send, scount, sdispl, MPI_DOUBLE, recv, rcount,
                                              rdispl, MPI_DOUBLE, comm));
    return FSI_OK;
}

fsi_err fsi_comm_bcast(MPI_Comm comm, void *buf, int n, MPI_Datatype type, int root)
{
    FSI_CHECK(buf && n >= 0, FSI_ERR_ARG, "bad broadcast arguments (n = %d)", n);
    COMM_CHECK("MPI_Bcast", MPI_Bcast(buf, n, type, root, comm));
    return FSI_OK;
}

fsi_err fsi_comm_barrier(MPI_Comm comm)
{
    COMM_CHECK("MPI_Barrier", MPI_Barrier(comm));
    return FSI_OK;
}

fsi_err fsi_comm_init(int *argc, char ***argv)
{
    FSI_CHECK(MPI_Init(argc, argv) == MPI_SUCCESS, FSI_ERR_MPI, "MPI_Init failed");
    return fsi_comm_return_errors(MPI_COMM_WORLD);
}

void fsi_comm_finalize(void)
{
    MPI_Finalize();
}

bool fsi_comm_active(void)
{
    int on = 0, off = 0;
    MPI_Initialized(&on);
    MPI_Finalized(&off);
    return on && !off;
}
