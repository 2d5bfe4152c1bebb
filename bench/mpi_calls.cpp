// libcd-mpi-calls.so: what a run asks of MPI, counted.  Loaded before the MPI library
// (LD_PRELOAD), it intercepts the point-to-point and collective calls LAMMPS makes through the
// MPI profiling interface (each call goes on to PMPI_*), counts them and times them, and at
// MPI_Finalize prints per rank and per call: the number of calls, the seconds spent in them,
// microseconds per call and bytes per call (of the data sent).  Divided by the steps of the run,
// it says how many messages and reductions a time step costs and what each one takes; the time
// in a blocking call includes waiting for the other rank.
//
//     mpirun -np 2 -x LD_PRELOAD=build/lib/libcd-mpi-calls.so $LMP -in in.run 2> calls.txt
//
// With CD_MPI_CALLS_EVERY=S (seconds) it also prints, every S seconds of the run and per rank,
// the calls and microseconds per call of MPI_Send and MPI_Allreduce in that interval: a time
// series that shows when the transport got slower or faster during a long run (on a virtual
// machine, when the host moved the ranks' CPUs; cd-bench-core-latency).
#include <mpi.h>

#include <cstdio>
#include <cstdlib>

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

// the time series (CD_MPI_CALLS_EVERY): the calls and seconds of the current interval, its end
struct Series {
  double every = -1.0;    // < 0: not read yet; 0: off
  double origin = 0.0, next = 0.0;
  Tally interval[NCALLS];
};
Series series;

void report_interval(double now)
{
  int rank = 0;
  PMPI_Comm_rank(MPI_COMM_WORLD, &rank);
  const Tally &send = series.interval[SEND], &reduce = series.interval[ALLREDUCE];
  std::fprintf(stderr,
               "cd-mpi-calls-every rank %d t %9.2f s Send %8ld calls %7.3f us/call Allreduce %8ld "
               "calls %7.3f us/call\n",
               rank, now - series.origin, send.calls,
               send.calls ? 1e6 * send.seconds / send.calls : 0.0, reduce.calls,
               reduce.calls ? 1e6 * reduce.seconds / reduce.calls : 0.0);
  for (Tally &t : series.interval)
    t = Tally{};
}

void add_to_series(Call which, double start, double seconds)
{
  if (series.every < 0.0) {
    const char *every = std::getenv("CD_MPI_CALLS_EVERY");
    series.every = every ? std::atof(every) : 0.0;
    if (!(series.every > 0.0)) series.every = 0.0;
    series.origin = start;
    series.next = start + series.every;
  }
  if (series.every == 0.0) return;
  Tally &t = series.interval[which];
  t.seconds += seconds;
  t.calls++;
  const double now = start + seconds;
  if (now >= series.next) {
    report_interval(now);
    while (series.next <= now)
      series.next += series.every;
  }
}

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
  const double seconds = PMPI_Wtime() - start;
  Tally &t = tally[which];
  t.seconds += seconds;
  t.calls++;
  t.bytes += bytes;
  add_to_series(which, start, seconds);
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
  if (series.every > 0.0) report_interval(PMPI_Wtime());    // the last, shorter interval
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
