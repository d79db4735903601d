// StateHasher: FNV-1a over little-endian 8-byte words and raw text bytes.
#include "engine/core/state_hasher.h"

#include <cstring>

namespace flotilla {

void StateHasher::add_double(double v) {
  std::uint64_t bits = 0;
  std::memcpy(&bits, &v, sizeof bits);
  add_word(bits);
}

void StateHasher::add_doubles(const std::vector<double>& v) {
  add_word(v.size());
  for (double x : v) add_double(x);
}

void StateHasher::add_word(std::uint64_t v) {
  for (int i = 0; i < 8; ++i) add_byte(static_cast<unsigned char>((v >> (8 * i)) & 0xffU));
}

void StateHasher::add_text(std::string_view s) {
  add_word(s.size());
  for (char c : s) add_byte(static_cast<unsigned char>(c));
}

}  // namespace flotilla
