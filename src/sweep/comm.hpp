#pragma once
// The processes of one sweep: MPI ranks when the program was started by mpirun (and built with
// MPI), else one process. Only the calling thread of main talks to MPI (MPI_THREAD_FUNNELED).

#include <optional>
#include <string>

namespace boidloop::sweep {

class Comm {
 public:
  /// The processes of this program; initialises MPI on first call when mpirun started it. Throws
  /// std::runtime_error under mpirun with several ranks when built without MPI.
  static Comm& world();

  int rank() const { return rank_; }
  int size() const { return size_; }
  /// Ranks on this machine (for the default number of threads per rank).
  int local_size() const { return local_size_; }

  /// Rank 0's `text` on every rank.
  void broadcast(std::string& text) const;
  /// The sum over ranks.
  long long sum(long long value) const;
  void barrier() const;

  /// Sends `text` with `tag` to rank 0 (from another rank).
  void send_to_root(int tag, const std::string& text) const;
  /// On rank 0: a message that has arrived from any rank, as (tag, text), or nothing.
  std::optional<std::pair<int, std::string>> poll() const;

 private:
  Comm();
  int rank_ = 0;
  int size_ = 1;
  int local_size_ = 1;
};

/// This process's rank, without starting MPI when it has not been (0 outside mpirun).
int world_rank_from_environment();

}  // namespace boidloop::sweep
