// How a marking of a P/T net is packed into 64-bit words: each place gets the bits its largest
// count so far needs (a field never straddles two words), so a 1-safe net of 80 places is 10 bytes.
#pragma once

#include <bit>
#include <cstdint>
#include <vector>

namespace flotilla::spn {

class PtMarkingLayout {
 public:
  struct Field {
    std::uint32_t word = 0;
    std::uint32_t shift = 0;
    std::uint64_t mask = 0;  // (1 << bits) - 1, in the field's own position 0
  };

  // `bits[p]` bits for place p (1 to 31), fields assigned in place order.
  explicit PtMarkingLayout(const std::vector<int>& bits) : bits_(bits) {
    std::uint32_t word = 0;
    std::uint32_t used = 0;
    for (int b : bits_) {
      const auto width = static_cast<std::uint32_t>(b);
      if (used + width > 64) {
        ++word;
        used = 0;
      }
      fields_.push_back({word, used, (std::uint64_t{1} << width) - 1});
      used += width;
    }
    words_ = fields_.empty() ? 1 : static_cast<int>(word) + 1;
    bytes_ = static_cast<int>(word) * 8 + static_cast<int>((used + 7) / 8);
    if (bytes_ == 0) bytes_ = 1;
    place_at_bit_.assign(static_cast<std::size_t>(words_) * 64, -1);
    for (std::size_t p = 0; p < fields_.size(); ++p) {
      for (int b = 0; b < bits_[p]; ++b) {
        place_at_bit_[fields_[p].word * 64 + fields_[p].shift + static_cast<std::uint32_t>(b)] =
            static_cast<int>(p);
      }
    }
  }

  int words() const { return words_; }
  int bytes() const { return bytes_; }  // stored bytes per marking (the words' used prefix)
  const std::vector<int>& bits() const { return bits_; }
  const Field& field(int p) const { return fields_[static_cast<std::size_t>(p)]; }
  std::uint64_t max_value(int p) const { return field(p).mask; }
  int place_at_bit(int word, int bit) const {
    return place_at_bit_[static_cast<std::size_t>(word) * 64 + static_cast<std::size_t>(bit)];
  }

  int get(const std::uint64_t* w, int p) const {
    const Field& f = field(p);
    return static_cast<int>((w[f.word] >> f.shift) & f.mask);
  }
  // `v` must fit (0 <= v <= max_value(p)).
  void set(std::uint64_t* w, int p, int v) const {
    const Field& f = field(p);
    w[f.word] = (w[f.word] & ~(f.mask << f.shift)) | (static_cast<std::uint64_t>(v) << f.shift);
  }
  // Writes the whole marking into `w` (words() words, cleared first).
  void pack(const int* marking, std::uint64_t* w) const {
    for (int i = 0; i < words_; ++i) w[i] = 0;
    for (std::size_t p = 0; p < fields_.size(); ++p) set(w, static_cast<int>(p), marking[p]);
  }
  void unpack(const std::uint64_t* w, int* marking) const {
    for (std::size_t p = 0; p < fields_.size(); ++p) marking[p] = get(w, static_cast<int>(p));
  }

  // Bits that hold count `v` (at least 1).
  static int bits_for(int v) {
    return v <= 1 ? 1 : static_cast<int>(std::bit_width(static_cast<unsigned>(v)));
  }

 private:
  std::vector<int> bits_;
  std::vector<Field> fields_;
  std::vector<int> place_at_bit_;
  int words_ = 1;
  int bytes_ = 1;
};

}  // namespace flotilla::spn
