// Growing the state store's hash table (the states themselves never move).
#include "engine/spn/pt_state_store.h"

#include <algorithm>
#include <array>
#include <bit>

namespace flotilla::spn {

namespace {

// Slot bits above a state number for a table of `slots` (a power of two) slots.
std::uint32_t tag_mask_for(std::size_t slots) {
  const int c = std::countr_zero(slots);
  return c >= 32 ? 0 : ~((std::uint32_t{1} << c) - 1);
}

}  // namespace

PtStateStore::PtStateStore(int state_bytes, int words)
    : bytes_(static_cast<std::size_t>(state_bytes)), words_(words) {
  table_.assign(1 << 12, 0);
  mask_ = table_.size() - 1;
  tag_mask_ = tag_mask_for(table_.size());
}

// Every state is hashed again (read in number order, so the chunks stream), in batches whose new
// slots are prefetched before they are written.
void PtStateStore::grow() {
  std::vector<std::uint32_t> bigger(table_.size() * 2, 0);
  const std::size_t mask = bigger.size() - 1;
  tag_mask_ = tag_mask_for(bigger.size());
  std::vector<std::uint64_t> w(static_cast<std::size_t>(words_), 0);
  constexpr std::uint64_t kBatch = 32;
  std::array<std::uint64_t, kBatch> hashes{};
  for (std::uint64_t first = 0; first < size_; first += kBatch) {
    const std::uint64_t n = std::min(kBatch, size_ - first);
    for (std::uint64_t k = 0; k < n; ++k) {
      load(first + k, w.data());
      hashes[k] = hash(w.data(), words_);
      __builtin_prefetch(&bigger[static_cast<std::size_t>(hashes[k]) & mask]);
    }
    for (std::uint64_t k = 0; k < n; ++k) {
      std::size_t slot = static_cast<std::size_t>(hashes[k]) & mask;
      while (bigger[slot] != 0) slot = (slot + 1) & mask;
      bigger[slot] = tag_of(hashes[k]) | static_cast<std::uint32_t>(first + k + 1);
    }
  }
  table_ = std::move(bigger);
  mask_ = mask;
}

}  // namespace flotilla::spn
