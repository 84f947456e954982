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

  struct Message {
    int source = 0;
    int tag = 0;
    std::string text;
  };

  /// Sends `text` with `tag` to rank `to` (another rank).
  void send(int to, int tag, const std::string& text) const;
  /// A message that has arrived from any rank, or nothing (without waiting).
  std::optional<Message> poll() const;

  /// Prints "boidloop: error: WHY" and ends every rank (MPI_Abort), for an error that leaves the
  /// other ranks waiting; with one rank it only returns.
  void abort(const std::string& why) const;

 private:
  Comm();
  int rank_ = 0;
  int size_ = 1;
  int local_size_ = 1;
};

/// This process's rank, without starting MPI when it has not been (0 outside mpirun).
int world_rank_from_environment();

}  // namespace boidloop::sweep
