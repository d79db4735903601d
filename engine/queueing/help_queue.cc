// FIFO ring buffer and SJF binary heap of the operator's queue.
#include "engine/queueing/help_queue.h"

#include <utility>

namespace flotilla::queueing {

void HelpQueue::push(const Request& r) {
  if (discipline_ == Discipline::kFifo) {
    if (size_ == items_.size()) {  // grow: unroll the ring into a larger buffer
      std::vector<Request> bigger;
      bigger.reserve(items_.empty() ? 16 : 2 * items_.size());
      for (std::size_t i = 0; i < size_; ++i) bigger.push_back(items_[(head_ + i) % items_.size()]);
      bigger.resize(bigger.capacity());
      items_ = std::move(bigger);
      head_ = 0;
    }
    items_[(head_ + size_) % items_.size()] = r;
    ++size_;
    return;
  }
  if (size_ == items_.size()) items_.push_back(r);
  std::size_t i = size_++;
  items_[i] = r;
  sift_up(i);
}

void HelpQueue::sift_up(std::size_t i) {
  while (i > 0) {
    const std::size_t parent = (i - 1) / 2;
    if (!before(items_[i], items_[parent])) break;
    std::swap(items_[i], items_[parent]);
    i = parent;
  }
}

void HelpQueue::sift_down(std::size_t i) {
  for (;;) {
    const std::size_t l = 2 * i + 1;
    if (l >= size_) return;
    std::size_t best = l;
    if (l + 1 < size_ && before(items_[l + 1], items_[l])) best = l + 1;
    if (!before(items_[best], items_[i])) return;
    std::swap(items_[i], items_[best]);
    i = best;
  }
}

Request HelpQueue::pop_next() {
  if (discipline_ == Discipline::kFifo) {
    const Request r = items_[head_];
    head_ = (head_ + 1) % items_.size();
    --size_;
    return r;
  }
  const Request r = items_[0];
  --size_;
  if (size_ > 0) {
    items_[0] = items_[size_];
    sift_down(0);
  }
  return r;
}

const Request& HelpQueue::at(std::size_t i) const {
  return discipline_ == Discipline::kFifo ? items_[(head_ + i) % items_.size()] : items_[i];
}

std::size_t HelpQueue::ahead_of(const Request& r) const {
  std::size_t n = 0;
  for (std::size_t i = 0; i < size_; ++i) {
    const Request& o = at(i);
    if (o.sequence == r.sequence) continue;
    const bool first = discipline_ == Discipline::kFifo ? o.sequence < r.sequence : before(o, r);
    if (first) ++n;
  }
  return n;
}

bool HelpQueue::remove(std::uint64_t sequence) {
  std::size_t i = 0;
  while (i < size_ && at(i).sequence != sequence) ++i;
  if (i == size_) return false;
  if (discipline_ == Discipline::kFifo) {
    for (std::size_t j = i; j + 1 < size_; ++j) {
      items_[(head_ + j) % items_.size()] = items_[(head_ + j + 1) % items_.size()];
    }
    --size_;
    return true;
  }
  --size_;
  if (i < size_) {
    items_[i] = items_[size_];
    sift_down(i);
    sift_up(i);
  }
  return true;
}

void HelpQueue::clear() {
  head_ = 0;
  size_ = 0;
}

}  // namespace flotilla::queueing
