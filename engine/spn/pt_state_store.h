// The set of reached markings of an explicit state-space search: packed markings (a fixed number
// of bytes each) in chunks, indexed by an open-addressing hash table (linear probing) of 32-bit
// slots. A table of 2^c slots holds states numbered below 2^c, so a slot keeps the state number + 1
// in its low c bits and 32 - c bits of the marking's hash above them: most probes that would
// compare against another marking (a cache miss into the chunks) are settled by those bits.
// States keep the number they were inserted with, so the store is also the breadth-first queue.
#pragma once

#include <bit>
#include <cstdint>
#include <cstring>
#include <memory>
#include <utility>
#include <vector>

namespace flotilla::spn {

static_assert(std::endian::native == std::endian::little,
              "packed markings are stored as the low-order bytes of their words");

class PtStateStore {
 public:
  static constexpr std::uint64_t kMaxStates = 0xFFFF'FFFEULL;  // state numbers are 32-bit

  // `state_bytes` stored bytes per state; `words` 64-bit words the caller works in (the stored
  // bytes are their prefix; the rest must be zero).
  PtStateStore(int state_bytes, int words);

  static std::uint64_t hash(const std::uint64_t* w, int words) {
    std::uint64_t h = 0x9E3779B97F4A7C15ULL;
    for (int i = 0; i < words; ++i) {
      h ^= w[i];
      h *= 0xBF58476D1CE4E5B9ULL;
      h ^= h >> 31;
    }
    h *= 0x94D049BB133111EBULL;
    return h ^ (h >> 29);
  }

  // The state's number and whether it is new (copied in). Call only while size() < kMaxStates.
  std::pair<std::uint32_t, bool> insert(const std::uint64_t* w) {
    return insert(w, hash(w, words_));
  }
  // The same with the hash (hash(w, words())) computed already.
  std::pair<std::uint32_t, bool> insert(const std::uint64_t* w, std::uint64_t h) {
    if ((size_ + 1) * 4 > capacity() * 3) grow();
    const std::uint32_t tag = tag_of(h);
    std::size_t slot = static_cast<std::size_t>(h) & mask_;
    for (;;) {
      const std::uint32_t s = table_[slot];
      if (s == 0) break;
      if ((s & tag_mask_) == tag && std::memcmp(at((s & ~tag_mask_) - 1), w, bytes_) == 0) {
        return {(s & ~tag_mask_) - 1, false};
      }
      slot = (slot + 1) & mask_;
    }
    const auto index = static_cast<std::uint32_t>(size_);
    if ((size_ & (kChunkStates - 1)) == 0) {
      chunks_.push_back(std::make_unique_for_overwrite<unsigned char[]>(kChunkStates * bytes_));
    }
    std::memcpy(at(index), w, bytes_);
    table_[slot] = tag | (index + 1);
    ++size_;
    return {index, true};
  }

  // Hints for a batch of look-ups (memory-level parallelism: a state's successors are hashed
  // first, then their table slots fetched, then the markings those slots name, then looked up).
  void prefetch_slot(std::uint64_t h) const {
    __builtin_prefetch(&table_[static_cast<std::size_t>(h) & mask_]);
  }
  void prefetch_candidate(std::uint64_t h) const {
    const std::uint32_t s = table_[static_cast<std::size_t>(h) & mask_];
    if (s != 0 && (s & tag_mask_) == tag_of(h)) __builtin_prefetch(at((s & ~tag_mask_) - 1));
  }

  // The state's number, or -1 when it is not stored.
  std::int64_t find(const std::uint64_t* w) const {
    const std::uint64_t h = hash(w, words_);
    const std::uint32_t tag = tag_of(h);
    std::size_t slot = static_cast<std::size_t>(h) & mask_;
    for (;;) {
      const std::uint32_t s = table_[slot];
      if (s == 0) return -1;
      if ((s & tag_mask_) == tag && std::memcmp(at((s & ~tag_mask_) - 1), w, bytes_) == 0) {
        return (s & ~tag_mask_) - 1;
      }
      slot = (slot + 1) & mask_;
    }
  }

  // Copies state `index` into `w` (words() words, zero-padded).
  void load(std::uint64_t index, std::uint64_t* w) const {
    w[words_ - 1] = 0;
    std::memcpy(w, at(index), bytes_);
  }

  std::uint64_t size() const { return size_; }
  int state_bytes() const { return static_cast<int>(bytes_); }
  int words() const { return words_; }
  // Memory held: the chunks and the table, as allocated.
  std::uint64_t bytes() const {
    return chunks_.size() * kChunkStates * bytes_ + capacity() * sizeof(std::uint32_t);
  }

 private:
  static constexpr std::size_t kChunkStates = 1 << 16;

  std::size_t capacity() const { return mask_ + 1; }
  const unsigned char* at(std::uint64_t index) const {
    return chunks_[index >> 16].get() + (index & (kChunkStates - 1)) * bytes_;
  }
  unsigned char* at(std::uint64_t index) {
    return chunks_[index >> 16].get() + (index & (kChunkStates - 1)) * bytes_;
  }
  void grow();
  // The hash bits a slot keeps (the top 32 - c bits of the hash's upper half).
  std::uint32_t tag_of(std::uint64_t h) const {
    return static_cast<std::uint32_t>(h >> 32) & tag_mask_;
  }

  std::size_t bytes_;
  int words_;
  std::vector<std::unique_ptr<unsigned char[]>> chunks_;
  std::vector<std::uint32_t> table_;  // state number + 1; 0 = empty
  std::size_t mask_ = 0;
  std::uint32_t tag_mask_ = 0;  // the slot bits above the state number
  std::uint64_t size_ = 0;
};

}  // namespace flotilla::spn
