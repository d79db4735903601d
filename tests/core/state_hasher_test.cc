// StateHasher: equal inputs hash alike; every bit of a double, the order of fields and the
// boundaries of text count.
#include "engine/core/state_hasher.h"

#include <gtest/gtest.h>

#include <cmath>
#include <cstdint>

namespace flotilla {
namespace {

template <typename F>
std::uint64_t hash_of(F feed) {
  StateHasher h;
  feed(h);
  return h.value();
}

TEST(StateHasher, SameInputSameHash) {
  auto feed = [](StateHasher& h) {
    h.add_double(1.5);
    h.add_int(-3);
    h.add_text("boat0");
  };
  EXPECT_EQ(hash_of(feed), hash_of(feed));
  EXPECT_NE(hash_of(feed), StateHasher().value());
}

TEST(StateHasher, EveryBitOfADoubleCounts) {
  EXPECT_NE(hash_of([](StateHasher& h) { h.add_double(0.0); }),
            hash_of([](StateHasher& h) { h.add_double(-0.0); }));
  EXPECT_NE(hash_of([](StateHasher& h) { h.add_double(1.0); }),
            hash_of([](StateHasher& h) { h.add_double(std::nextafter(1.0, 2.0)); }));
}

TEST(StateHasher, OrderAndTextBoundariesCount) {
  EXPECT_NE(hash_of([](StateHasher& h) {
              h.add_int(1);
              h.add_int(2);
            }),
            hash_of([](StateHasher& h) {
              h.add_int(2);
              h.add_int(1);
            }));
  EXPECT_NE(hash_of([](StateHasher& h) {
              h.add_text("ab");
              h.add_text("c");
            }),
            hash_of([](StateHasher& h) {
              h.add_text("a");
              h.add_text("bc");
            }));
  EXPECT_NE(hash_of([](StateHasher& h) {
              h.add_doubles({1.0, 2.0});
            }),
            hash_of([](StateHasher& h) {
              h.add_doubles({1.0});
              h.add_doubles({2.0});
            }));
}

}  // namespace
}  // namespace flotilla
