// libcd-mpi-calls.so: what a run asks of MPI, counted.  Loaded before the MPI library
// (LD_PRELOAD), it intercepts the point-to-point and collective calls LAMMPS makes through the
// MPI profiling interface (each call goes on to PMPI_*), counts them and times them, and at
// MPI_Finalize prints per rank and per call: the number of calls, the seconds spent in them,
// microseconds per call and bytes per call (of the data sent).  Divided by the steps of the run,
// it says how many messages and reductions a time step costs and what each one takes; the time
// in a blocking call includes waiting for the other rank.
//
//     mpirun -np 2 -x LD_PRELOAD=build/lib/libcd-mpi-calls.so $LMP -in in.run 2> calls.txt
#include <mpi.h>

#include <cstdio>

namespace {

enum Call { SEND, ISEND, RECV, IRECV, WAIT, WAITALL, SENDRECV, ALLREDUCE, BCAST, BARRIER, NCALLS };
const char *const NAMES[NCALLS] = {"Send",    "Isend",    "Recv",      "Irecv", "Wait",
                                   "Waitall", "Sendrecv", "Allreduce", "Bcast", "Barrier"};

struct Tally {
  long calls = 0;
  long bytes = 0;
  double seconds = 0.0;
};
Tally tally[NCALLS];

long size_of(MPI_Datatype type, int count)
{
  int size = 0;
  PMPI_Type_size(type, &size);
  return static_cast<long>(size) * count;
}

// Run `call` (a PMPI function's result), counting it under `which` with `bytes` of data.
template <class F> int counted(Call which, long bytes, F call)
{
  const double start = PMPI_Wtime();
  const int result = call();
  Tally &t = tally[which];
  t.seconds += PMPI_Wtime() - start;
  t.calls++;
  t.bytes += bytes;
  return result;
}

}    // namespace

extern "C" {

int MPI_Send(const void *buf, int count, MPI_Datatype type, int dest, int tag, MPI_Comm comm)
{
  return counted(SEND, size_of(type, count), [&] {
    return PMPI_Send(buf, count, type, dest, tag, comm);
  });
}

int MPI_Isend(const void *buf, int count, MPI_Datatype type, int dest, int tag, MPI_Comm comm,
              MPI_Request *request)
{
  return counted(ISEND, size_of(type, count), [&] {
    return PMPI_Isend(buf, count, type, dest, tag, comm, request);
  });
}

int MPI_Recv(void *buf, int count, MPI_Datatype type, int source, int tag, MPI_Comm comm,
             MPI_Status *status)
{
  return counted(RECV, 0, [&] {
    return PMPI_Recv(buf, count, type, source, tag, comm, status);
  });
}

int MPI_Irecv(void *buf, int count, MPI_Datatype type, int source, int tag, MPI_Comm comm,
              MPI_Request *request)
{
  return counted(IRECV, 0, [&] {
    return PMPI_Irecv(buf, count, type, source, tag, comm, request);
  });
}

int MPI_Wait(MPI_Request *request, MPI_Status *status)
{
  return counted(WAIT, 0, [&] {
    return PMPI_Wait(request, status);
  });
}

int MPI_Waitall(int count, MPI_Request requests[], MPI_Status statuses[])
{
  return counted(WAITALL, 0, [&] {
    return PMPI_Waitall(count, requests, statuses);
  });
}

int MPI_Sendrecv(const void *sendbuf, int sendcount, MPI_Datatype sendtype, int dest, int sendtag,
                 void *recvbuf, int recvcount, MPI_Datatype recvtype, int source, int recvtag,
                 MPI_Comm comm, MPI_Status *status)
{
  return counted(SENDRECV, size_of(sendtype, sendcount), [&] {
    return PMPI_Sendrecv(sendbuf, sendcount, sendtype, dest, sendtag, recvbuf, recvcount, recvtype,
                         source, recvtag, comm, status);
  });
}

int MPI_Allreduce(const void *sendbuf, void *recvbuf, int count, MPI_Datatype type, MPI_Op op,
                  MPI_Comm comm)
{
  return counted(ALLREDUCE, size_of(type, count), [&] {
    return PMPI_Allreduce(sendbuf, recvbuf, count, type, op, comm);
  });
}

int MPI_Bcast(void *buf, int count, MPI_Datatype type, int root, MPI_Comm comm)
{
  return counted(BCAST, size_of(type, count), [&] {
    return PMPI_Bcast(buf, count, type, root, comm);
  });
}

int MPI_Barrier(MPI_Comm comm)
{
  return counted(BARRIER, 0, [&] {
    return PMPI_Barrier(comm);
  });
}

int MPI_Finalize()
{
  int rank = 0;
  PMPI_Comm_rank(MPI_COMM_WORLD, &rank);
  for (int k = 0; k < NCALLS; k++) {
    const Tally &t = tally[k];
    if (t.calls == 0) continue;
    std::fprintf(stderr,
                 "cd-mpi-calls rank %d %-9s %10ld calls %10.4f s %9.3f us/call %8ld B/call\n", rank,
                 NAMES[k], t.calls, t.seconds, 1e6 * t.seconds / t.calls, t.bytes / t.calls);
  }
  return PMPI_Finalize();
}

}    // extern "C"
