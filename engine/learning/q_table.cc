// Dense and keyed Q-tables.
#include "engine/learning/q_table.h"

#include <algorithm>
#include <bit>
#include <stdexcept>

namespace flotilla::learning {

QTable::QTable(int actions, std::uint64_t dense_states, double initial_value)
    : actions_(actions), dense_states_(dense_states), initial_(initial_value) {
  if (actions < 1) throw std::invalid_argument("a Q-table needs at least one action");
  if (dense_states_ > 0) {
    values_.assign(dense_states_ * static_cast<std::uint64_t>(actions_), initial_);
    keys_.resize(dense_states_);
    for (std::uint64_t k = 0; k < dense_states_; ++k) keys_[k] = k;
  }
}

double* QTable::row(std::uint64_t key) {
  if (dense()) {
    if (key >= dense_states_) throw std::out_of_range("state key beyond the dense Q-table");
    return values_.data() + key * static_cast<std::uint64_t>(actions_);
  }
  const auto [it, inserted] = index_.try_emplace(key, keys_.size());
  if (inserted) {
    keys_.push_back(key);
    values_.insert(values_.end(), static_cast<std::size_t>(actions_), initial_);
  }
  return values_.data() + it->second * static_cast<std::size_t>(actions_);
}

const double* QTable::find(std::uint64_t key) const {
  if (dense()) {
    return key < dense_states_ ? values_.data() + key * static_cast<std::uint64_t>(actions_)
                               : nullptr;
  }
  const auto it = index_.find(key);
  return it == index_.end() ? nullptr
                            : values_.data() + it->second * static_cast<std::size_t>(actions_);
}

double QTable::value(std::uint64_t key, int action) const {
  const double* r = find(key);
  return r != nullptr ? r[action] : initial_;
}

double QTable::max_value(std::uint64_t key) const {
  const double* r = find(key);
  if (r == nullptr) return initial_;
  return *std::max_element(r, r + actions_);
}

int QTable::greedy_action(std::uint64_t key) const {
  const double* r = find(key);
  if (r == nullptr) return 0;
  int best = 0;
  for (int a = 1; a < actions_; ++a) {
    if (r[a] > r[best]) best = a;
  }
  return best;
}

std::uint64_t QTable::content_hash() const {
  std::uint64_t h = 1469598103934665603ULL;
  auto mix = [&h](std::uint64_t v) {
    for (int i = 0; i < 8; ++i) {
      h ^= (v >> (8 * i)) & 0xffU;
      h *= 1099511628211ULL;
    }
  };
  std::vector<std::uint64_t> sorted = keys_;
  std::sort(sorted.begin(), sorted.end());
  mix(static_cast<std::uint64_t>(actions_));
  for (const std::uint64_t k : sorted) {
    mix(k);
    const double* r = find(k);
    for (int a = 0; a < actions_; ++a) mix(std::bit_cast<std::uint64_t>(r[a]));
  }
  return h;
}

}  // namespace flotilla::learning
