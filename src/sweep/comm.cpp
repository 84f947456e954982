#include "sweep/comm.hpp"

#include <cstdio>
#include <cstdlib>
#include <stdexcept>
#include <string_view>
#include <vector>

#ifdef BOIDLOOP_HAVE_MPI
#include <mpi.h>

#include "core/errors.hpp"
#endif

namespace boidloop::sweep {

namespace {

// The first of `names` set in the environment, as an integer, or `fallback`.
int env_int(std::initializer_list<const char*> names, int fallback) {
  for (const char* n : names)
    if (const char* v = std::getenv(n); v != nullptr && *v != '\0') return std::atoi(v);
  return fallback;
}

// Set by OpenMPI's mpirun, by PMIx launchers (srun --mpi=pmix) and by PMI-1/2 launchers.
bool launched_by_mpi() {
  return env_int({"OMPI_COMM_WORLD_SIZE", "PMIX_RANK", "PMI_SIZE"}, -1) >= 0;
}

#ifdef BOIDLOOP_HAVE_MPI
void finalize_at_exit() {
  int finalized = 0;
  MPI_Finalized(&finalized);
  if (!finalized) MPI_Finalize();
}
#endif

}  // namespace

int world_rank_from_environment() {
  return env_int({"OMPI_COMM_WORLD_RANK", "PMIX_RANK", "PMI_RANK"}, 0);
}

Comm& Comm::world() {
  static Comm comm;
  return comm;
}

Comm::Comm() {
#ifndef BOIDLOOP_HAVE_MPI
  // Each rank would run the whole sweep into the same directory.
  if (launched_by_mpi() && env_int({"OMPI_COMM_WORLD_SIZE", "PMI_SIZE"}, 1) > 1)
    throw EnvironmentError(
        "this boidloop was built without MPI (no MPI found when it was configured), so under "
        "mpirun every rank would run the whole sweep; run it without mpirun, or install MPI "
        "(Debian: libopenmpi-dev) and build again");
#else
  if (!launched_by_mpi()) return;
  int provided = 0;
  MPI_Init_thread(nullptr, nullptr, MPI_THREAD_FUNNELED, &provided);
  std::atexit(finalize_at_exit);
  MPI_Comm_rank(MPI_COMM_WORLD, &rank_);
  MPI_Comm_size(MPI_COMM_WORLD, &size_);
  local_size_ = env_int({"OMPI_COMM_WORLD_LOCAL_SIZE", "SLURM_NTASKS_PER_NODE"}, 1);
  if (local_size_ < 1) local_size_ = 1;
#endif
}

void Comm::broadcast(std::string& text) const {
  if (size_ == 1) return;
#ifdef BOIDLOOP_HAVE_MPI
  long long n = static_cast<long long>(text.size());
  MPI_Bcast(&n, 1, MPI_LONG_LONG, 0, MPI_COMM_WORLD);
  text.resize(static_cast<std::size_t>(n));
  MPI_Bcast(text.data(), static_cast<int>(n), MPI_CHAR, 0, MPI_COMM_WORLD);
#else
  (void)text;  // one process: rank 0's text is already here
#endif
}

long long Comm::sum(long long value) const {
  if (size_ == 1) return value;
  long long total = value;
#ifdef BOIDLOOP_HAVE_MPI
  MPI_Allreduce(&value, &total, 1, MPI_LONG_LONG, MPI_SUM, MPI_COMM_WORLD);
#endif
  return total;
}

void Comm::barrier() const {
#ifdef BOIDLOOP_HAVE_MPI
  if (size_ > 1) MPI_Barrier(MPI_COMM_WORLD);
#endif
}

void Comm::send(int to, int tag, const std::string& text) const {
#ifdef BOIDLOOP_HAVE_MPI
  MPI_Send(text.data(), static_cast<int>(text.size()), MPI_CHAR, to, tag, MPI_COMM_WORLD);
#else
  (void)to;
  (void)tag;
  (void)text;
#endif
}

std::optional<Comm::Message> Comm::poll() const {
#ifdef BOIDLOOP_HAVE_MPI
  if (size_ == 1) return std::nullopt;
  int flag = 0;
  MPI_Status status;
  MPI_Iprobe(MPI_ANY_SOURCE, MPI_ANY_TAG, MPI_COMM_WORLD, &flag, &status);
  if (!flag) return std::nullopt;
  int count = 0;
  MPI_Get_count(&status, MPI_CHAR, &count);
  Message m{status.MPI_SOURCE, status.MPI_TAG, std::string(static_cast<std::size_t>(count), '\0')};
  MPI_Recv(m.text.data(), count, MPI_CHAR, m.source, m.tag, MPI_COMM_WORLD, MPI_STATUS_IGNORE);
  return m;
#else
  return std::nullopt;
#endif
}

void Comm::abort(const std::string& why) const {
  if (size_ == 1) return;
  std::fprintf(stderr, "boidloop: error: %s\n", why.c_str());
  std::fflush(stderr);
#ifdef BOIDLOOP_HAVE_MPI
  MPI_Abort(MPI_COMM_WORLD, 2);
#endif
}

}  // namespace boidloop::sweep
