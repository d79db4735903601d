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

// The packed markings in state-number order, in chunks (up to 4 Mi states) that never move.
class PtMarkingChunks {
 public:
  explicit PtMarkingChunks(int state_bytes)
      : bytes_(static_cast<std::size_t>(state_bytes)),
        shift_(chunk_shift(bytes_)),
        chunk_states_(std::size_t{1} << shift_),
        tail_mask_(bytes_ % 8 == 0 ? ~std::uint64_t{0}
                                   : (std::uint64_t{1} << (bytes_ % 8 * 8)) - 1) {}

  // Stores marking `index`, the next one (index == the number stored so far), from `words` words:
  // whole words are written, the bytes past the marking land where the next one will be written
  // (or in the padding).
  void append(std::uint64_t index, const std::uint64_t* w, int words) {
    if ((index & (chunk_states_ - 1)) == 0) {
      chunks_.emplace_back(chunk_states_ * bytes_ + kPadBytes);
    }
    unsigned char* stored = write_at(index);
    for (std::size_t i = 0; i < static_cast<std::size_t>(words); ++i) {
      std::memcpy(stored + 8 * i, &w[i], 8);
    }
  }
  const unsigned char* at(std::uint64_t index) const {
    return chunks_[index >> shift_].data() + (index & (chunk_states_ - 1)) * bytes_;
  }
  // Copies marking `index` into `w` (`words` words, zero-padded).
  void load(std::uint64_t index, std::uint64_t* w, int words) const {
    const unsigned char* stored = at(index);
    for (std::size_t i = 0; i < static_cast<std::size_t>(words); ++i) {
      std::memcpy(&w[i], stored + 8 * i, 8);  // past the marking: the next one or the padding
    }
    w[words - 1] &= tail_mask_;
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
  std::size_t state_bytes() const { return bytes_; }
  // Memory the first `states` markings occupy: the full chunks, then the used part of the last in
  // whole pages (huge ones where they are used; a chunk's mapping costs memory only where written).
  std::uint64_t bytes(std::uint64_t states) const;

 private:
  unsigned char* write_at(std::uint64_t index) {
    return chunks_[index >> shift_].data() + (index & (chunk_states_ - 1)) * bytes_;
  }
  // 4 Mi states a chunk (whole huge pages), fewer for markings past 16 bytes so that a chunk
  // stays within 64 MiB (a mapping is reserved whole).
  static int chunk_shift(std::size_t bytes) {
    int shift = 22;
    while (shift > 12 && (std::size_t{1} << shift) * bytes > (std::size_t{64} << 20)) --shift;
    return shift;
  }
  static constexpr std::size_t kPadBytes = 8;  // words are read and written past a chunk's last
                                               // state (words * 8 - bytes < 8)

  std::size_t bytes_;
  int shift_;  // log2 of the states a chunk
  std::size_t chunk_states_;
  std::uint64_t tail_mask_;  // the bytes of a marking's last, partly used word
  std::vector<PtZeroedMemory> chunks_;
};

// The hash of a marking's words (both stores).
inline std::uint64_t pt_hash(const std::uint64_t* w, int words) {
  std::uint64_t h = 0x9E3779B97F4A7C15ULL;
  for (int i = 0; i < words; ++i) {
    h ^= w[i];
    h *= 0xBF58476D1CE4E5B9ULL;
    h ^= h >> 31;
  }
  h *= 0x94D049BB133111EBULL;
  return h ^ (h >> 29);
}

class PtStateStore {
 public:
  static constexpr std::uint64_t kMaxStates = 0xFFFF'FFFEULL;  // state numbers are 32-bit

  // `state_bytes` stored bytes per state; `words` 64-bit words the caller works in (the stored
  // bytes are their prefix; the rest must be zero).
  PtStateStore(int state_bytes, int words);

  static std::uint64_t hash(const std::uint64_t* w, int words) { return pt_hash(w, words); }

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
      if ((s & tag_mask_) == tag && chunks_.equal(chunks_.at((s & ~tag_mask_) - 1), w)) {
        return {(s & ~tag_mask_) - 1, false};
      }
      slot = (slot + 1) & mask_;
    }
    const auto index = static_cast<std::uint32_t>(size_);
    chunks_.append(index, w, words_);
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
    if (s != 0 && (s & tag_mask_) == tag_of(h)) {
      __builtin_prefetch(chunks_.at((s & ~tag_mask_) - 1));
    }
  }

  // The state's number, or -1 when it is not stored.
  std::int64_t find(const std::uint64_t* w) const {
    const std::uint64_t h = hash(w, words_);
    const std::uint32_t tag = tag_of(h);
    std::size_t slot = static_cast<std::size_t>(h) & mask_;
    for (;;) {
      const std::uint32_t s = table_[slot];
      if (s == 0) return -1;
      if ((s & tag_mask_) == tag && chunks_.equal(chunks_.at((s & ~tag_mask_) - 1), w)) {
        return (s & ~tag_mask_) - 1;
      }
      slot = (slot + 1) & mask_;
    }
  }

  // Copies state `index` into `w` (words() words, zero-padded).
  void load(std::uint64_t index, std::uint64_t* w) const { chunks_.load(index, w, words_); }
  bool contains(const std::uint64_t* w) const { return find(w) >= 0; }

  std::uint64_t size() const { return size_; }
  int state_bytes() const { return static_cast<int>(chunks_.state_bytes()); }
  int words() const { return words_; }
  // Memory held: the table and the markings.
  std::uint64_t bytes() const { return chunks_.bytes(size_) + capacity() * sizeof(std::uint32_t); }

 private:
  std::size_t capacity() const { return mask_ + 1; }
  void grow();
  // The hash bits a slot keeps (the top 32 - c bits of the hash's upper half).
  std::uint32_t tag_of(std::uint64_t h) const {
    return static_cast<std::uint32_t>(h >> 32) & tag_mask_;
  }

  int words_;
  PtMarkingChunks chunks_;
  PtZeroedMemory table_memory_;
  std::uint32_t* table_ = nullptr;  // state number + 1 (and tag bits); 0 = empty
  std::size_t mask_ = 0;
  std::uint32_t tag_mask_ = 0;  // the slot bits above the state number
  std::uint64_t size_ = 0;
};

// Hash compaction (Wolper and Leroy): the table keeps only a 64-bit hash of each marking (its
// lowest bit forced to 1, so 63 bits), never the marking, so a look-up is one random access. Two
// markings with the same hash count as one: the second, and what only it leads to, is lost, so the
// states found are a lower bound, exact with probability at least 1 - n(n - 1) / 2^64 for n states
// (omission_bound()). The markings are still stored in number order: they are the queue.
class PtHashCompactedStore {
 public:
  static constexpr std::uint64_t kMaxStates = PtStateStore::kMaxStates;

  PtHashCompactedStore(int state_bytes, int words);

  static std::uint64_t hash(const std::uint64_t* w, int words) { return pt_hash(w, words); }

  // Whether the hash was new (the marking is then stored as state size() - 1).
  bool insert(const std::uint64_t* w, std::uint64_t h) {
    if ((size_ + 1) * 4 > capacity() * 3) grow();
    const std::uint64_t key = h | 1;
    std::size_t slot = static_cast<std::size_t>(h >> 1) & mask_;
    for (;;) {
      const std::uint64_t s = table_[slot];
      if (s == 0) break;
      if (s == key) return false;
      slot = (slot + 1) & mask_;
    }
    chunks_.append(size_, w, words_);
    table_[slot] = key;
    ++size_;
    return true;
  }
  bool insert(const std::uint64_t* w) { return insert(w, hash(w, words_)); }
  void prefetch_slot(std::uint64_t h) const {
    __builtin_prefetch(&table_[static_cast<std::size_t>(h >> 1) & mask_]);
  }
  void prefetch_candidate(std::uint64_t /*h*/) const {}  // nothing past the slot is read
  bool contains(const std::uint64_t* w) const {
    const std::uint64_t h = hash(w, words_);
    std::size_t slot = static_cast<std::size_t>(h >> 1) & mask_;
    for (;;) {
      const std::uint64_t s = table_[slot];
      if (s == 0) return false;
      if (s == (h | 1)) return true;
      slot = (slot + 1) & mask_;
    }
  }
  void load(std::uint64_t index, std::uint64_t* w) const { chunks_.load(index, w, words_); }

  std::uint64_t size() const { return size_; }
  int state_bytes() const { return static_cast<int>(chunks_.state_bytes()); }
  int words() const { return words_; }
  std::uint64_t bytes() const { return chunks_.bytes(size_) + capacity() * sizeof(std::uint64_t); }
  // The bound above on the probability that some state was lost, for the states stored.
  double omission_bound() const;

 private:
  std::size_t capacity() const { return mask_ + 1; }
  void grow();

  int words_;
  PtMarkingChunks chunks_;
  PtZeroedMemory table_memory_;
  std::uint64_t* table_ = nullptr;  // hash | 1; 0 = empty
  std::size_t mask_ = 0;
  std::uint64_t size_ = 0;
};

}  // namespace flotilla::spn
