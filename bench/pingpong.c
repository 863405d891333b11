/* SPDX-License-Identifier: MIT
 * bench/pingpong.c - MPI latency and bandwidth between ranks 0 and 1 on this machine, for the
 * weak-scaling model of bench/run_suite.sh: prints "latency_s <t>" (half the round trip of an
 * 8-byte message) and "bandwidth_Bps <b>" (1 MiB messages). Build: mpicc -O2 pingpong.c. */
#include <mpi.h>
#include <stdio.h>
#include <stdlib.h>

static double roundtrip(int rank, char *buf, int bytes, int reps)
{
    MPI_Barrier(MPI_COMM_WORLD);
    const double t0 = MPI_Wtime();
    for (int k = 0; k < reps; k++) {
        if (rank == 0) {
            MPI_Send(buf, bytes, MPI_BYTE, 1, 0, MPI_COMM_WORLD);
            MPI_Recv(buf, bytes, MPI_BYTE, 1, 0, MPI_COMM_WORLD, MPI_STATUS_IGNORE);
        } else if (rank == 1) {
            MPI_Recv(buf, bytes, MPI_BYTE, 0, 0, MPI_COMM_WORLD, MPI_STATUS_IGNORE);
            MPI_Send(buf, bytes, MPI_BYTE, 0, 0, MPI_COMM_WORLD);
        }
    }
    return (MPI_Wtime() - t0) / reps;
}

int main(int argc, char **argv)
{
    MPI_Init(&argc, &argv);
    int rank, size;
    MPI_Comm_rank(MPI_COMM_WORLD, &rank);
    MPI_Comm_size(MPI_COMM_WORLD, &size);
    if (size < 2) {
        fprintf(stderr, "pingpong needs 2 ranks\n");
        MPI_Abort(MPI_COMM_WORLD, 2);
    }
    char *buf = calloc(1 << 20, 1);
    roundtrip(rank, buf, 8, 1000); /* warm up */
    const double lat = 0.5 * roundtrip(rank, buf, 8, 20000);
    const double big = 0.5 * roundtrip(rank, buf, 1 << 20, 200);
    if (rank == 0) {
        printf("latency_s %.3e\nbandwidth_Bps %.3e\n", lat, (double)(1 << 20) / (big - lat));
    }
    free(buf);
    MPI_Finalize();
    return 0;
}
