// The operator's waiting line: requests waiting for the one server, taken FIFO (by arrival) or
// SJF (smallest drawn service time first, ties by arrival). Storage grows to the largest queue
// seen and is reused, so a long simulation allocates nothing per request.
#pragma once

#include <cstddef>
#include <cstdint>
#include <vector>

namespace flotilla::queueing {

enum class Discipline { kFifo, kSjf };

struct Request {
  double arrival_s = 0.0;
  double service_s = 0.0;      // drawn when the request arrives (SJF knows it)
  std::uint64_t sequence = 0;  // arrival order, for FIFO and SJF ties
  int boat = -1;               // -1 in the plain queue
  int type = 0;                // index into the types; -1 for a repair job
};

class HelpQueue {
 public:
  explicit HelpQueue(Discipline discipline = Discipline::kFifo) : discipline_(discipline) {}

  Discipline discipline() const { return discipline_; }
  void push(const Request& r);
  // The next request to serve (queue not empty), removed.
  Request pop_next();
  std::size_t size() const { return size_; }
  bool empty() const { return size_ == 0; }
  void clear();

  // For the Leave action (a waiting request withdrawn, thesis 7.2): the i-th waiting request in
  // storage order (FIFO: arrival order; SJF: heap order), i < size(); how many waiting requests
  // are served before `r`; and the removal of the request with `sequence` (false: not waiting).
  const Request& at(std::size_t i) const;
  std::size_t ahead_of(const Request& r) const;
  bool remove(std::uint64_t sequence);

 private:
  void sift_down(std::size_t i);
  void sift_up(std::size_t i);
  static bool before(const Request& a, const Request& b) {
    return a.service_s < b.service_s || (a.service_s == b.service_s && a.sequence < b.sequence);
  }

  Discipline discipline_;
  std::vector<Request> items_;  // FIFO: a ring buffer; SJF: a binary min-heap
  std::size_t head_ = 0;        // FIFO ring start
  std::size_t size_ = 0;
};

}  // namespace flotilla::queueing
