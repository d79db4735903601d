// Growing the state store's hash table (the states themselves never move).
#include "engine/spn/pt_state_store.h"

namespace flotilla::spn {

PtStateStore::PtStateStore(int state_bytes, int words)
    : bytes_(static_cast<std::size_t>(state_bytes)), words_(words) {
  table_.assign(1 << 12, 0);
  mask_ = table_.size() - 1;
}

void PtStateStore::grow() {
  std::vector<std::uint32_t> bigger(table_.size() * 2, 0);
  const std::size_t mask = bigger.size() - 1;
  std::vector<std::uint64_t> w(static_cast<std::size_t>(words_), 0);
  for (std::uint64_t i = 0; i < size_; ++i) {
    load(i, w.data());
    std::size_t slot = static_cast<std::size_t>(hash(w.data(), words_)) & mask;
    while (bigger[slot] != 0) slot = (slot + 1) & mask;
    bigger[slot] = static_cast<std::uint32_t>(i + 1);
  }
  table_ = std::move(bigger);
  mask_ = mask;
}

}  // namespace flotilla::spn
