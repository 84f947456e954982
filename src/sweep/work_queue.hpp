#pragma once
// The run indices a process's worker threads take one at a time: all of them at the start on
// rank 0, or as rank 0 hands them out to another rank. Workers wait while the queue is open and
// empty; closing it says no more will come.

#include <condition_variable>
#include <cstddef>
#include <deque>
#include <mutex>
#include <optional>

namespace boidloop::sweep {

class WorkQueue {
 public:
  void push(int index);
  /// No more pushes: waiting workers get nothing once the queue is empty.
  void close();
  /// Drops what is queued and closes: workers stop after the index they hold.
  void cancel();

  /// The next index, waiting for one while the queue is open; nothing once closed and empty.
  std::optional<int> take();
  /// The next index without waiting, or nothing.
  std::optional<int> try_take();

  std::size_t size() const;
  /// Workers now waiting in take().
  int waiting() const;

 private:
  mutable std::mutex mutex_;
  std::condition_variable ready_;
  std::deque<int> items_;
  bool closed_ = false;
  int waiting_ = 0;
};

}  // namespace boidloop::sweep
