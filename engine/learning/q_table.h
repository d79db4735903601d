// Tabular action values Q(s, a): dense (states numbered 0..n-1) or keyed by a 64-bit state code
// and grown on first visit (the FullState joint space is too large to preallocate). Rows are kept
// in first-visit order, and files list them by key, so nothing depends on hash order.
#pragma once

#include <cstddef>
#include <cstdint>
#include <unordered_map>
#include <vector>

namespace flotilla::learning {

class QTable {
 public:
  // `dense_states` > 0: keys 0..dense_states-1, all present from the start (Q = initial_value).
  // 0: keyed, a row appears when first written.
  QTable(int actions, std::uint64_t dense_states, double initial_value = 0.0);

  int actions() const { return actions_; }
  bool dense() const { return dense_states_ > 0; }
  std::uint64_t dense_states() const { return dense_states_; }
  double initial_value() const { return initial_; }

  // The row of `key` to write (created in a keyed table).
  double* row(std::uint64_t key);
  // The row of `key`, or nullptr when a keyed table has never seen it (read as initial_value).
  const double* find(std::uint64_t key) const;
  double value(std::uint64_t key, int action) const;
  double max_value(std::uint64_t key) const;
  // The action of the largest value; ties go to the lowest index.
  int greedy_action(std::uint64_t key) const;

  std::size_t rows() const { return keys_.size(); }
  // Keys in first-visit order (dense: 0..n-1).
  const std::vector<std::uint64_t>& keys() const { return keys_; }
  // FNV-1a over the keys (sorted) and the values' bits: equal tables, equal hashes.
  std::uint64_t content_hash() const;

 private:
  int actions_;
  std::uint64_t dense_states_;
  double initial_;
  std::vector<double> values_;  // rows() x actions
  std::vector<std::uint64_t> keys_;
  std::unordered_map<std::uint64_t, std::size_t>
      index_;  // keyed tables only; lookup, never iterated
};

}  // namespace flotilla::learning
