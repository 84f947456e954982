#include "sweep/work_queue.hpp"

namespace boidloop::sweep {

void WorkQueue::push(int index) {
  {
    const std::lock_guard lock(mutex_);
    items_.push_back(index);
  }
  ready_.notify_one();
}

void WorkQueue::close() {
  {
    const std::lock_guard lock(mutex_);
    closed_ = true;
  }
  ready_.notify_all();
}

void WorkQueue::cancel() {
  {
    const std::lock_guard lock(mutex_);
    items_.clear();
    closed_ = true;
  }
  ready_.notify_all();
}

std::optional<int> WorkQueue::take() {
  std::unique_lock lock(mutex_);
  ++waiting_;
  ready_.wait(lock, [this] { return !items_.empty() || closed_; });
  --waiting_;
  if (items_.empty()) return std::nullopt;
  const int index = items_.front();
  items_.pop_front();
  return index;
}

std::optional<int> WorkQueue::try_take() {
  const std::lock_guard lock(mutex_);
  if (items_.empty()) return std::nullopt;
  const int index = items_.front();
  items_.pop_front();
  return index;
}

std::size_t WorkQueue::size() const {
  const std::lock_guard lock(mutex_);
  return items_.size();
}

int WorkQueue::waiting() const {
  const std::lock_guard lock(mutex_);
  return waiting_;
}

}  // namespace boidloop::sweep
