// cd-bench-mpi-exchange: the MPI transport under LAMMPS's ghost communication, measured.
//
// Each pair of ranks (0-1, 2-3, ...) swaps messages as CommBrick's forward and reverse
// communication does (MPI_Irecv, MPI_Send, MPI_Wait, one message each way), for message sizes
// from 8 doubles up, and times an MPI_Allreduce of 8 doubles (a barostat's stress sum).  It
// prints microseconds per exchange: a jump at some size is the transport switching protocol
// (Open MPI's shared-memory btl: eager copies below btl_vader_eager_limit, 4 KiB by default,
// a rendezvous and a single-copy mechanism above it).
//
//     mpirun -np 2 build/bin/cd-bench-mpi-exchange [repetitions]
#include <mpi.h>

#include <cstdio>
#include <cstdlib>
#include <vector>

namespace {

double exchange_time(std::vector<double> &send, std::vector<double> &recv, int count, int partner,
                     int repetitions)
{
  MPI_Barrier(MPI_COMM_WORLD);
  const double start = MPI_Wtime();
  for (int k = 0; k < repetitions; ++k) {
    MPI_Request request;
    MPI_Irecv(recv.data(), count, MPI_DOUBLE, partner, 0, MPI_COMM_WORLD, &request);
    MPI_Send(send.data(), count, MPI_DOUBLE, partner, 0, MPI_COMM_WORLD);
    MPI_Wait(&request, MPI_STATUS_IGNORE);
  }
  return (MPI_Wtime() - start) / repetitions;
}

double allreduce_time(int repetitions)
{
  double local[8] = {0.0}, global[8];
  MPI_Barrier(MPI_COMM_WORLD);
  const double start = MPI_Wtime();
  for (int k = 0; k < repetitions; ++k)
    MPI_Allreduce(local, global, 8, MPI_DOUBLE, MPI_SUM, MPI_COMM_WORLD);
  return (MPI_Wtime() - start) / repetitions;
}

}    // namespace

int main(int argc, char **argv)
{
  MPI_Init(&argc, &argv);
  int me = 0, nprocs = 1;
  MPI_Comm_rank(MPI_COMM_WORLD, &me);
  MPI_Comm_size(MPI_COMM_WORLD, &nprocs);
  const int repetitions = argc > 1 ? std::atoi(argv[1]) : 20000;
  if (nprocs % 2 != 0 || repetitions < 1) {
    if (me == 0)
      std::fprintf(stderr, "cd-bench-mpi-exchange: an even number of ranks, repetitions >= 1\n");
    MPI_Finalize();
    return 1;
  }
  const int partner = me ^ 1;
  const int max_count = 8192;
  std::vector<double> send(max_count, 1.0), recv(max_count, 0.0);
  if (me == 0) std::printf("doubles  bytes  us/exchange\n");
  for (int count = 8; count <= max_count; count *= 2) {
    exchange_time(send, recv, count, partner, repetitions / 10 + 1);    // warm up
    const double t = exchange_time(send, recv, count, partner, repetitions);
    if (me == 0) std::printf("%7d  %6d  %.2f\n", count, 8 * count, 1e6 * t);
  }
  const double t = allreduce_time(repetitions);
  if (me == 0) std::printf("allreduce of 8 doubles: %.2f us\n", 1e6 * t);
  MPI_Finalize();
  return 0;
}
