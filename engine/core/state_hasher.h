// A 64-bit FNV-1a hash of a run's state, fed field by field (the bits of doubles, integers and
// length-prefixed text), so that two runs in the same state hash alike and a golden test can
// store one number for a whole run.
#pragma once

#include <cstdint>
#include <string_view>
#include <vector>

namespace flotilla {

class StateHasher {
 public:
  // The exact bits (0.0 and -0.0 differ, every NaN payload counts).
  void add_double(double v);
  void add_doubles(const std::vector<double>& v);
  void add_int(std::int64_t v) { add_word(static_cast<std::uint64_t>(v)); }
  void add_word(std::uint64_t v);
  void add_bool(bool v) { add_word(v ? 1U : 0U); }
  // The length first, so that ("ab", "c") and ("a", "bc") differ.
  void add_text(std::string_view s);

  std::uint64_t value() const { return h_; }

 private:
  void add_byte(unsigned char b) {
    h_ ^= b;
    h_ *= 0x100000001b3ULL;
  }
  std::uint64_t h_ = 0xcbf29ce484222325ULL;
};

}  // namespace flotilla
