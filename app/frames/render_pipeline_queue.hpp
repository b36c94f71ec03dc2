#pragma once
// A bounded first-in first-out queue between two threads of the render pipeline.
//
// push() waits while the queue is full (back-pressure: the faster side slows to the pace of the
// slower one instead of piling up items), pop() waits while it is empty. Two ways to end:
//   - close(): the producer is done; pop() still hands out what is queued, then returns nullopt.
//     push() after close() is a logic error.
//   - abort(): a stage failed; every waiting and later push() returns false and every pop()
//     returns nullopt at once, queued items are dropped (their owner cleans up).
// The storage is a ring of `capacity` slots allocated once, so pushing and popping allocate
// nothing (T's own move may, e.g. a moved std::vector does not).
#include <condition_variable>
#include <cstddef>
#include <mutex>
#include <optional>
#include <stdexcept>
#include <vector>

namespace ff {

template <typename T>
class BoundedQueue {
 public:
  // capacity >= 1 (else std::invalid_argument).
  explicit BoundedQueue(std::size_t capacity) : ring_(capacity) {
    if (capacity == 0) throw std::invalid_argument("BoundedQueue: capacity must be at least 1");
  }
  BoundedQueue(const BoundedQueue&) = delete;
  BoundedQueue& operator=(const BoundedQueue&) = delete;

  // Appends `item`, waiting while the queue is full. False (item not queued) once aborted.
  // Throws std::logic_error after close().
  bool push(T item) {
    std::unique_lock lock(mutex_);
    if (closed_ && !aborted_) throw std::logic_error("BoundedQueue: push() after close()");
    not_full_.wait(lock, [this] { return aborted_ || size_ < ring_.size(); });
    if (aborted_) return false;
    ring_[(head_ + size_) % ring_.size()] = std::move(item);
    ++size_;
    lock.unlock();
    not_empty_.notify_one();
    return true;
  }

  // The oldest item, waiting while the queue is empty and open; nullopt once closed and
  // drained, or aborted.
  std::optional<T> pop() {
    std::unique_lock lock(mutex_);
    not_empty_.wait(lock, [this] { return aborted_ || closed_ || size_ > 0; });
    if (aborted_ || size_ == 0) return std::nullopt;
    std::optional<T> item(std::move(ring_[head_]));
    head_ = (head_ + 1) % ring_.size();
    --size_;
    lock.unlock();
    not_full_.notify_one();
    return item;
  }

  void close() {
    {
      std::lock_guard lock(mutex_);
      closed_ = true;
    }
    not_empty_.notify_all();
  }

  void abort() {
    {
      std::lock_guard lock(mutex_);
      aborted_ = true;
    }
    not_empty_.notify_all();
    not_full_.notify_all();
  }

  std::size_t size() const {
    std::lock_guard lock(mutex_);
    return size_;
  }
  std::size_t capacity() const { return ring_.size(); }
  bool aborted() const {
    std::lock_guard lock(mutex_);
    return aborted_;
  }

 private:
  mutable std::mutex mutex_;
  std::condition_variable not_full_, not_empty_;
  std::vector<T> ring_;
  std::size_t head_ = 0, size_ = 0;
  bool closed_ = false, aborted_ = false;
};

}  // namespace ff
