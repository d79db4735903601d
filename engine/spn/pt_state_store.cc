// Growing the state store's hash table (the states themselves never move), and its memory.
#include "engine/spn/pt_state_store.h"

#include <sys/mman.h>

#include <algorithm>
#include <array>
#include <bit>
#include <cmath>
#include <new>

namespace flotilla::spn {

namespace {

constexpr std::size_t kHugePage = std::size_t{2} << 20;

// Slot bits above a state number for a table of `slots` (a power of two) slots.
std::uint32_t tag_mask_for(std::size_t slots) {
  const int c = std::countr_zero(slots);
  return c >= 32 ? 0 : ~((std::uint32_t{1} << c) - 1);
}

}  // namespace

PtZeroedMemory::PtZeroedMemory(std::size_t bytes) : bytes_(bytes) {
  void* p = mmap(nullptr, bytes_, PROT_READ | PROT_WRITE,
                 MAP_PRIVATE | MAP_ANONYMOUS | MAP_NORESERVE, -1, 0);
  if (p == MAP_FAILED) throw std::bad_alloc();
  data_ = static_cast<unsigned char*>(p);
  // Only advice: without transparent huge pages the memory works the same, only slower.
  if (bytes_ >= kHugePage) (void)madvise(p, bytes_, MADV_HUGEPAGE);
}

PtZeroedMemory::~PtZeroedMemory() {
  if (data_ != nullptr) munmap(data_, bytes_);
}

PtStateStore::PtStateStore(int state_bytes, int words) : words_(words), chunks_(state_bytes) {
  constexpr std::size_t kSlots = 1 << 12;
  table_memory_ = PtZeroedMemory(kSlots * sizeof(std::uint32_t));
  table_ = reinterpret_cast<std::uint32_t*>(table_memory_.data());
  mask_ = kSlots - 1;
  tag_mask_ = tag_mask_for(kSlots);
}

std::uint64_t PtMarkingChunks::bytes(std::uint64_t states) const {
  const std::uint64_t full = states / chunk_states_;
  const std::uint64_t used = (states % chunk_states_) * bytes_;
  const std::uint64_t page = used >= kHugePage ? kHugePage : 4096;
  return full * (chunk_states_ * bytes_ + kPadBytes) + (used + page - 1) / page * page;
}

// Every state is hashed again (read in number order, so the chunks stream), in batches whose new
// slots are prefetched before they are written.
void PtStateStore::grow() {
  const std::size_t slots = capacity() * 2;
  PtZeroedMemory memory(slots * sizeof(std::uint32_t));
  auto* bigger = reinterpret_cast<std::uint32_t*>(memory.data());
  const std::size_t mask = slots - 1;
  tag_mask_ = tag_mask_for(slots);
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
  table_memory_ = std::move(memory);
  table_ = bigger;
  mask_ = mask;
}

PtHashCompactedStore::PtHashCompactedStore(int state_bytes, int words)
    : words_(words), chunks_(state_bytes) {
  constexpr std::size_t kSlots = 1 << 12;
  table_memory_ = PtZeroedMemory(kSlots * sizeof(std::uint64_t));
  table_ = reinterpret_cast<std::uint64_t*>(table_memory_.data());
  mask_ = kSlots - 1;
}

double PtHashCompactedStore::omission_bound() const {
  const auto n = static_cast<double>(size_);
  return std::min(1.0, n * (n - 1) / std::ldexp(1.0, 64));
}

// The keys are the hashes: growing reads the old table only (in order), never a marking.
void PtHashCompactedStore::grow() {
  const std::size_t slots = capacity() * 2;
  PtZeroedMemory memory(slots * sizeof(std::uint64_t));
  auto* bigger = reinterpret_cast<std::uint64_t*>(memory.data());
  const std::size_t mask = slots - 1;
  for (std::size_t i = 0; i < capacity(); ++i) {
    const std::uint64_t key = table_[i];
    if (key == 0) continue;
    std::size_t slot = static_cast<std::size_t>(key >> 1) & mask;
    while (bigger[slot] != 0) slot = (slot + 1) & mask;
    bigger[slot] = key;
  }
  table_memory_ = std::move(memory);
  table_ = bigger;
  mask_ = mask;
}

}  // namespace flotilla::spn
