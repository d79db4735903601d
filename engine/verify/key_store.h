// A set of byte strings (the verifier's canonical state keys) numbered in insertion order, stored
// flat: the keys back to back in one byte arena, and an open-addressing table (linear probing,
// load <= 1/2) of 64-bit slots holding key number + 1 in the low 32 bits and 32 bits of the key's
// hash above, so most probes that miss never touch the arena. No per-key allocation.
#pragma once

#include <cstdint>
#include <string_view>
#include <utility>
#include <vector>

namespace flotilla::verify {

class KeyStore {
 public:
  KeyStore();
  // The key's number, and whether it was new (then it is size() - 1).
  std::pair<std::uint32_t, bool> insert(std::string_view key);
  std::size_t size() const { return offsets_.size() - 1; }
  std::string_view key(std::uint32_t number) const;
  // Bytes held: arena, offsets and table, as allocated.
  std::uint64_t bytes() const;

 private:
  void grow();
  std::vector<char> arena_;
  std::vector<std::uint64_t> offsets_;  // key i = arena_[offsets_[i], offsets_[i + 1])
  std::vector<std::uint64_t> slots_;    // 0: empty
  std::uint64_t mask_ = 0;
};

// 64-bit hash of a byte string (multiply-xorshift over 8-byte words).
std::uint64_t hash_bytes(std::string_view bytes);

}  // namespace flotilla::verify
