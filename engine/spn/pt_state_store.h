// The set of reached markings of an explicit state-space search: packed markings (a fixed number
// of bytes each) in chunks, indexed by an open-addressing hash table (linear probing) of 32-bit
// slots. A table of 2^c slots holds states numbered below 2^c, so a slot keeps the state number + 1
// in its low c bits and 32 - c bits of the marking's hash above them: most probes that would
// compare against another marking (a cache miss into the chunks) are settled by those bits.
// States keep the number they were inserted with, so the store is also the breadth-first queue.
// Big tables and chunks are anonymous mappings advised as transparent huge pages: a look-up is two
// random accesses into up to gigabytes, and with 4 KiB pages each of them also missed the TLB.
#pragma once

#include <bit>
#include <cstddef>
#include <cstdint>
#include <cstring>
#include <utility>
#include <vector>

namespace flotilla::spn {

static_assert(std::endian::native == std::endian::little,
              "packed markings are stored as the low-order bytes of their words");

// Zero-filled memory from an anonymous mapping (huge pages advised from 2 MiB up); pages cost
// memory once touched. Throws std::bad_alloc when the mapping fails.
class PtZeroedMemory {
 public:
  PtZeroedMemory() = default;
  explicit PtZeroedMemory(std::size_t bytes);
  ~PtZeroedMemory();
  PtZeroedMemory(PtZeroedMemory&& other) noexcept
      : data_(std::exchange(other.data_, nullptr)), bytes_(std::exchange(other.bytes_, 0)) {}
  PtZeroedMemory& operator=(PtZeroedMemory&& other) noexcept {
    std::swap(data_, other.data_);
    std::swap(bytes_, other.bytes_);
    return *this;
  }
  PtZeroedMemory(const PtZeroedMemory&) = delete;
  PtZeroedMemory& operator=(const PtZeroedMemory&) = delete;

  unsigned char* data() const { return data_; }
  std::size_t bytes() const { return bytes_; }

 private:
  unsigned char* data_ = nullptr;
  std::size_t bytes_ = 0;
};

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
      if ((s & tag_mask_) == tag && equal(at((s & ~tag_mask_) - 1), w)) {
        return {(s & ~tag_mask_) - 1, false};
      }
      slot = (slot + 1) & mask_;
    }
    const auto index = static_cast<std::uint32_t>(size_);
    if ((size_ & (kChunkStates - 1)) == 0) {
      chunks_.emplace_back(kChunkStates * bytes_ + kPadBytes);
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
      if ((s & tag_mask_) == tag && equal(at((s & ~tag_mask_) - 1), w)) {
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
  // Memory held: the table, and the chunks' pages the states occupy (a chunk's mapping costs
  // memory only where it is written).
  std::uint64_t bytes() const;

 private:
  static constexpr int kChunkShift = 22;  // 4 Mi states a chunk: whole huge pages
  static constexpr std::size_t kChunkStates = std::size_t{1} << kChunkShift;
  static constexpr std::size_t kPadBytes = 8;  // a word may be read past a chunk's last state

  std::size_t capacity() const { return mask_ + 1; }
  const unsigned char* at(std::uint64_t index) const {
    return chunks_[index >> kChunkShift].data() + (index & (kChunkStates - 1)) * bytes_;
  }
  unsigned char* at(std::uint64_t index) {
    return chunks_[index >> kChunkShift].data() + (index & (kChunkStates - 1)) * bytes_;
  }
  // A stored marking against w, a word at a time (the bytes past the marking are masked off; w's
  // are zero), without a call to memcmp.
  bool equal(const unsigned char* stored, const std::uint64_t* w) const {
    std::size_t i = 0;
    for (; i + 8 <= bytes_; i += 8) {
      std::uint64_t v;
      std::memcpy(&v, stored + i, 8);
      if (v != w[i / 8]) return false;
    }
    if (i == bytes_) return true;
    std::uint64_t v;
    std::memcpy(&v, stored + i, 8);
    return (v & tail_mask_) == w[i / 8];
  }
  void grow();
  // The hash bits a slot keeps (the top 32 - c bits of the hash's upper half).
  std::uint32_t tag_of(std::uint64_t h) const {
    return static_cast<std::uint32_t>(h >> 32) & tag_mask_;
  }

  std::size_t bytes_;
  int words_;
  std::uint64_t tail_mask_;  // the bytes of a marking's last, partly used word
  std::vector<PtZeroedMemory> chunks_;
  PtZeroedMemory table_memory_;
  std::uint32_t* table_ = nullptr;  // state number + 1 (and tag bits); 0 = empty
  std::size_t mask_ = 0;
  std::uint32_t tag_mask_ = 0;  // the slot bits above the state number
  std::uint64_t size_ = 0;
};

}  // namespace flotilla::spn
