// KeyStore (key_store.h): flat storage and lookup of canonical state keys.
#include "engine/verify/key_store.h"

#include <cstring>

namespace flotilla::verify {
namespace {

constexpr std::uint64_t kMul = 0x9E3779B97F4A7C15ull;

std::uint64_t mix(std::uint64_t h) {
  h ^= h >> 32;
  h *= 0xD6E8FEB86659FD93ull;
  h ^= h >> 32;
  return h;
}

// Slot value for key `number` with hash tag `tag` (the hash's high 32 bits).
std::uint64_t slot_of(std::uint32_t number, std::uint32_t tag) {
  return (static_cast<std::uint64_t>(tag) << 32) | (static_cast<std::uint64_t>(number) + 1);
}

}  // namespace

std::uint64_t hash_bytes(std::string_view bytes) {
  std::uint64_t h = kMul ^ bytes.size();
  std::size_t i = 0;
  for (; i + 8 <= bytes.size(); i += 8) {
    std::uint64_t w = 0;
    std::memcpy(&w, bytes.data() + i, 8);
    h = (h ^ mix(w * kMul)) * kMul;
  }
  std::uint64_t tail = 0;
  std::memcpy(&tail, bytes.data() + i, bytes.size() - i);
  h = (h ^ mix(tail * kMul + bytes.size())) * kMul;
  return mix(h);
}

KeyStore::KeyStore() : offsets_{0}, slots_(1024, 0), mask_(1023) {}

std::string_view KeyStore::key(std::uint32_t number) const {
  return {arena_.data() + offsets_[number], offsets_[number + 1] - offsets_[number]};
}

std::pair<std::uint32_t, bool> KeyStore::insert(std::string_view key_bytes) {
  const std::uint64_t h = hash_bytes(key_bytes);
  const auto tag = static_cast<std::uint32_t>(h >> 32);
  for (std::uint64_t i = h & mask_;; i = (i + 1) & mask_) {
    const std::uint64_t s = slots_[i];
    if (s == 0) break;
    if (static_cast<std::uint32_t>(s >> 32) != tag) continue;
    const auto number = static_cast<std::uint32_t>((s & 0xFFFFFFFFull) - 1);
    if (key(number) == key_bytes) return {number, false};
  }
  const auto number = static_cast<std::uint32_t>(size());
  arena_.insert(arena_.end(), key_bytes.begin(), key_bytes.end());
  offsets_.push_back(arena_.size());
  if (2 * (size() + 1) > slots_.size()) {
    grow();  // reinserts every key, the new one included
  } else {
    std::uint64_t i = h & mask_;
    while (slots_[i] != 0) i = (i + 1) & mask_;
    slots_[i] = slot_of(number, tag);
  }
  return {number, true};
}

void KeyStore::grow() {
  std::vector<std::uint64_t> slots(slots_.size() * 2, 0);
  const std::uint64_t mask = slots.size() - 1;
  for (std::uint32_t k = 0; k < size(); ++k) {
    // The table index needs the low hash bits, which the slot does not keep: rehash the key.
    const std::uint64_t h = hash_bytes(key(k));
    std::uint64_t i = h & mask;
    while (slots[i] != 0) i = (i + 1) & mask;
    slots[i] = slot_of(k, static_cast<std::uint32_t>(h >> 32));
  }
  slots_ = std::move(slots);
  mask_ = mask;
}

std::uint64_t KeyStore::bytes() const {
  return arena_.capacity() + offsets_.capacity() * sizeof(std::uint64_t) +
         slots_.capacity() * sizeof(std::uint64_t);
}

}  // namespace flotilla::verify
