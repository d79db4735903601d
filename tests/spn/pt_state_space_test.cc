// The packed state-space engine of P/T nets: packing, the state store, growing place widths,
// incomplete and interrupted searches, Liveness by bottom SCCs, the dining-philosophers generator
// and the PNML writer, stubborn sets giving the full search's deadlock verdict, and hash
// compaction finding the exact search's states and answering only what they prove.
#include <gtest/gtest.h>

#include <algorithm>
#include <array>
#include <cstdlib>
#include <filesystem>
#include <map>
#include <set>

#include "engine/core/file_io.h"
#include "engine/spn/pt_generators.h"
#include "engine/spn/pt_marking_layout.h"
#include "engine/spn/pt_net.h"
#include "engine/spn/pt_state_store.h"
#include "tests/support/source_paths.h"

namespace flotilla::spn {
namespace {

// ../shared/data/pnml (FLOTILLA_SHARED_DIR in the environment overrides ../shared).
const std::string kDir = test_support::shared_path("data/pnml");

PtNet parse(const std::string& text) {
  DiagnosticSink sink;
  auto net = import_pnml(text, "t.pnml", sink);
  for (const Diagnostic& d : sink.diagnostics()) ADD_FAILURE() << d.format();
  return net.value_or(PtNet{});
}

std::uint64_t power_of_three(int n) {
  std::uint64_t v = 1;
  for (int i = 0; i < n; ++i) v *= 3;
  return v;
}

TEST(PtMarkingLayout, PacksFieldsWithoutStraddlingWords) {
  // 40 + 30 bits: the 30-bit field cannot share the first word's 24 free bits.
  const PtMarkingLayout layout({20, 20, 30, 1});
  EXPECT_EQ(layout.words(), 2);
  EXPECT_EQ(layout.bytes(), 8 + 4);  // 31 bits used in the second word
  std::vector<int> m = {1'000'000, 5, 1 << 29, 1}, back(4);
  std::vector<std::uint64_t> w(2);
  layout.pack(m.data(), w.data());
  layout.unpack(w.data(), back.data());
  EXPECT_EQ(back, m);
  EXPECT_EQ(layout.place_at_bit(1, 0), 2);
  EXPECT_EQ(layout.place_at_bit(1, 30), 3);
  EXPECT_EQ(PtMarkingLayout::bits_for(0), 1);
  EXPECT_EQ(PtMarkingLayout::bits_for(4), 3);
}

TEST(PtStateStore, InsertsFindsAndKeepsNumbersAcrossGrowth) {
  PtStateStore store(3, 1);
  for (std::uint64_t i = 0; i < 100'000; ++i) {
    const std::uint64_t w = i * 97 % 16'777'216;  // 3 bytes, all distinct
    const auto [index, fresh] = store.insert(&w);
    ASSERT_TRUE(fresh);
    ASSERT_EQ(index, i);
  }
  for (std::uint64_t i = 0; i < 100'000; i += 999) {
    const std::uint64_t w = i * 97 % 16'777'216;
    EXPECT_EQ(store.find(&w), static_cast<std::int64_t>(i));
    EXPECT_FALSE(store.insert(&w).second);
    std::uint64_t back = ~0ULL;
    store.load(i, &back);
    EXPECT_EQ(back, w);
  }
  const std::uint64_t absent = 16'777'215;
  EXPECT_EQ(store.find(&absent), -1);
  EXPECT_EQ(store.size(), 100'000u);
  EXPECT_LT(store.bytes(), 100'000u * 24);
}

TEST(PtStateStore, MarkingsOfSeveralWordsKeepTheirBytes) {
  // 10 bytes in 2 words: states are written and read a word at a time, overhanging the next one.
  PtStateStore store(10, 2);
  auto marking = [](std::uint64_t i) {
    return std::array<std::uint64_t, 2>{i * 0x9E3779B97F4A7C15ULL, (i * 7919) & 0xFFFF};
  };
  for (std::uint64_t i = 0; i < 50'000; ++i) {
    const auto w = marking(i);
    ASSERT_EQ(store.insert(w.data()), std::make_pair(static_cast<std::uint32_t>(i), true));
  }
  for (std::uint64_t i = 0; i < 50'000; i += 7) {
    const auto w = marking(i);
    std::array<std::uint64_t, 2> back{~0ULL, ~0ULL};
    store.load(i, back.data());
    ASSERT_EQ(back, w) << i;
    EXPECT_EQ(store.find(w.data()), static_cast<std::int64_t>(i));
  }
  auto other = marking(3);
  other[1] ^= 0x100;  // differs in the last stored byte only
  EXPECT_EQ(store.find(other.data()), -1);
}

TEST(PtStateStore, LargeMarkingsGetSmallerChunks) {
  // 4 000 bytes a marking: a chunk of 4 Mi of them would be a 16 GB mapping.
  constexpr int kWords = 500;
  PtStateStore store(kWords * 8, kWords);
  std::vector<std::uint64_t> w(kWords, 0), back(kWords, 0);
  for (std::uint64_t i = 0; i < 20'000; ++i) {
    w[i % kWords] = i + 1;
    ASSERT_TRUE(store.insert(w.data()).second);
  }
  store.load(19'999, back.data());
  EXPECT_EQ(back, w);
  EXPECT_EQ(store.find(w.data()), 19'999);
  EXPECT_LT(store.bytes(), std::uint64_t{20'000} * 4'000 + (std::uint64_t{4} << 20));
}

TEST(PtHashCompactedStore, KeepsHashesOnlyAndStillTheMarkingsInOrder) {
  PtHashCompactedStore store(3, 1);
  for (std::uint64_t i = 0; i < 100'000; ++i) {
    const std::uint64_t w = i * 97 % 16'777'216;
    ASSERT_TRUE(store.insert(&w));
  }
  for (std::uint64_t i = 0; i < 100'000; i += 999) {
    const std::uint64_t w = i * 97 % 16'777'216;
    EXPECT_TRUE(store.contains(&w));
    EXPECT_FALSE(store.insert(&w));
    std::uint64_t back = ~0ULL;
    store.load(i, &back);
    EXPECT_EQ(back, w);
  }
  const std::uint64_t absent = 16'777'215;
  EXPECT_FALSE(store.contains(&absent));
  EXPECT_EQ(store.size(), 100'000u);
  // n (n - 1) / 2^64 for n = 100 000
  EXPECT_NEAR(store.omission_bound(), 1e5 * (1e5 - 1) / 18446744073709551616.0, 1e-20);
}

// src holds `n` tokens; t moves one to dst at a time: n + 1 markings in a line, then a deadlock.
std::string counter_net(int n) {
  return R"(<pnml><net id="c" type="http://www.pnml.org/version-2009/grammar/ptnet"><page id="g">
<place id="src"><initialMarking><text>)" +
         std::to_string(n) + R"(</text></initialMarking></place><place id="dst"/>
<transition id="t"/><arc id="1" source="src" target="t"/><arc id="2" source="t" target="dst"/>
</page></net></pnml>)";
}

TEST(PtAnalysis, PlacesOutgrowingTheirBitsAreRepacked) {
  const PtAnalysis a = analyse(parse(counter_net(300)));
  ASSERT_TRUE(a.complete);
  EXPECT_EQ(a.states, 301u);
  EXPECT_EQ(a.edges, 300u);
  EXPECT_EQ(a.max_tokens_in_place, 300);
  EXPECT_EQ(a.max_tokens_per_marking, 300);
  EXPECT_TRUE(a.deadlock);
  EXPECT_FALSE(a.stable_marking);
  EXPECT_GE(a.repacks, 3);      // dst: 1 bit, then 2, 3, ... up to 9
  EXPECT_EQ(a.state_bytes, 3);  // 9 bits for src, 9 or 10 for dst
}

TEST(PtAnalysis, MaxStatesGivesAnIncompleteSearchAndNoAnswers) {
  PtSearchOptions o;
  o.max_states = 100;
  const PtAnalysis a = analyse(dining_philosophers(6), o);
  EXPECT_FALSE(a.complete);
  EXPECT_EQ(a.states, 100u);
  const PtContestAnswers c = contest_answers(a);
  EXPECT_EQ(c.one_safe, PtVerdict::kUnknown);  // 1-safe so far, but only so far
  EXPECT_EQ(c.liveness, a.deadlock ? PtVerdict::kFalse : PtVerdict::kUnknown);
  EXPECT_EQ(c.deadlock, a.deadlock ? PtVerdict::kTrue : PtVerdict::kUnknown);
}

TEST(PtAnalysis, AStopRequestEndsTheSearchAsInterrupted) {
  StopFlag stop;
  stop.request();
  PtSearchOptions o;
  o.stop = &stop;
  const PtAnalysis a = analyse(dining_philosophers(8), o);
  EXPECT_TRUE(a.interrupted);
  EXPECT_FALSE(a.complete);
  EXPECT_EQ(contest_answers(a).deadlock, PtVerdict::kUnknown);
}

TEST(PtAnalysis, LivenessNeedsEveryBottomComponentToEnableEveryTransition) {
  // a <-> b by t1/t2 is live; adding t3: a -> c (c a sink with a self-loop t4) is not: the bottom
  // component {c} never enables t1.
  const std::string head =
      R"(<pnml><net id="l" type="http://www.pnml.org/version-2009/grammar/ptnet"><page id="g">
<place id="a"><initialMarking><text>1</text></initialMarking></place><place id="b"/>
<transition id="t1"/><transition id="t2"/>
<arc id="1" source="a" target="t1"/><arc id="2" source="t1" target="b"/>
<arc id="3" source="b" target="t2"/><arc id="4" source="t2" target="a"/>)";
  const PtAnalysis live = analyse(parse(head + "</page></net></pnml>"));
  EXPECT_TRUE(live.live_known);
  EXPECT_TRUE(live.live);
  EXPECT_FALSE(live.deadlock);
  const PtAnalysis not_live = analyse(parse(head + R"(<place id="c"/>
<transition id="t3"/><transition id="t4"/>
<arc id="5" source="a" target="t3"/><arc id="6" source="t3" target="c"/>
<arc id="7" source="c" target="t4"/><arc id="8" source="t4" target="c"/></page></net></pnml>)"));
  EXPECT_TRUE(not_live.live_known);
  EXPECT_FALSE(not_live.live);
  EXPECT_FALSE(not_live.deadlock);
  EXPECT_TRUE(not_live.quasi_live);
}

TEST(PtGenerators, PhilosophersHaveThreeToTheNMarkingsAndOneDeadlock) {
  for (int n = 2; n <= 9; ++n) {
    SCOPED_TRACE(n);
    const PtAnalysis a = analyse(dining_philosophers(n));
    EXPECT_EQ(a.states, power_of_three(n));
    EXPECT_TRUE(a.deadlock);
    EXPECT_TRUE(a.one_safe);
    EXPECT_TRUE(a.quasi_live);
    EXPECT_FALSE(a.live);
  }
}

TEST(PtGenerators, WrittenPnmlReadsBackTheSameNet) {
  PtNet net = dining_philosophers(4);
  net.transitions[0].pre[0].weight = 3;  // a weight that needs an inscription
  const PtNet back = parse(write_pnml(net));
  EXPECT_EQ(back.name, "Philosophers-PT-000004");
  EXPECT_EQ(back.places, net.places);
  EXPECT_EQ(back.initial, net.initial);
  ASSERT_EQ(back.transitions.size(), net.transitions.size());
  auto sorted = [](const std::vector<PtArc>& arcs) {
    std::vector<std::pair<int, int>> out;
    out.reserve(arcs.size());
    for (const PtArc& a : arcs) out.emplace_back(a.place, a.weight);
    std::sort(out.begin(), out.end());
    return out;
  };
  for (std::size_t t = 0; t < net.transitions.size(); ++t) {
    EXPECT_EQ(back.transitions[t].id, net.transitions[t].id);
    EXPECT_EQ(sorted(back.transitions[t].pre), sorted(net.transitions[t].pre));
    EXPECT_EQ(sorted(back.transitions[t].post), sorted(net.transitions[t].post));
  }
}

// (source, target) of every arc, by node ids.
std::set<std::pair<std::string, std::string>> arc_pairs(const PtNet& net) {
  std::set<std::pair<std::string, std::string>> out;
  for (const PtTransition& t : net.transitions) {
    for (const PtArc& a : t.pre) out.emplace(net.places[static_cast<std::size_t>(a.place)], t.id);
    for (const PtArc& a : t.post) out.emplace(t.id, net.places[static_cast<std::size_t>(a.place)]);
  }
  return out;
}

TEST(PtGenerators, PhilosophersAreTheContestsNets) {
  if (!std::filesystem::is_directory(kDir)) GTEST_SKIP() << kDir << " is missing (no ../shared)";
  for (int n : {5, 10}) {
    SCOPED_TRACE(n);
    const std::string model = n == 5 ? "Philosophers-PT-000005" : "Philosophers-PT-000010";
    std::string path = kDir;
    path += "/" + model + "/model.pnml";
    const auto text = read_file(path);
    ASSERT_TRUE(text);
    const PtNet shipped = parse(*text);
    const PtNet made = dining_philosophers(n);
    EXPECT_EQ(made.name, shipped.name);
    EXPECT_EQ(std::set<std::string>(made.places.begin(), made.places.end()),
              std::set<std::string>(shipped.places.begin(), shipped.places.end()));
    EXPECT_EQ(arc_pairs(made), arc_pairs(shipped));
    EXPECT_EQ(made.transitions.size(), shipped.transitions.size());
  }
}

// The plainest possible search (markings as vectors in a std::map, enabling tested from scratch):
// a second opinion on the 10 shipped nets that have no reference answers.
struct NaiveResult {
  std::uint64_t states = 0, edges = 0;
  int max_in_place = 0, max_total = 0;
  bool deadlock = false, quasi_live = false, one_safe = false, stable = false;
};

NaiveResult naive_search(const PtNet& net) {
  NaiveResult r;
  std::map<std::vector<int>, int> seen{{net.initial, 0}};
  std::vector<std::vector<int>> queue{net.initial};
  std::vector<char> fired(net.transitions.size(), 0), stable(net.places.size(), 1);
  for (std::size_t i = 0; i < queue.size(); ++i) {
    const std::vector<int> m = queue[i];
    int total = 0;
    for (std::size_t p = 0; p < m.size(); ++p) {
      r.max_in_place = std::max(r.max_in_place, m[p]);
      total += m[p];
      if (m[p] != net.initial[p]) stable[p] = 0;
    }
    r.max_total = std::max(r.max_total, total);
    bool any = false;
    for (std::size_t t = 0; t < net.transitions.size(); ++t) {
      std::vector<int> next = m;
      bool ok = true;
      for (const PtArc& a : net.transitions[t].pre) {
        next[static_cast<std::size_t>(a.place)] -= a.weight;
      }
      for (int v : next) ok = ok && v >= 0;
      if (!ok) continue;
      for (const PtArc& a : net.transitions[t].post) {
        next[static_cast<std::size_t>(a.place)] += a.weight;
      }
      any = true;
      fired[t] = 1;
      ++r.edges;
      if (seen.emplace(next, static_cast<int>(queue.size())).second) queue.push_back(next);
    }
    r.deadlock = r.deadlock || !any;
  }
  r.states = queue.size();
  r.one_safe = r.max_in_place <= 1;
  r.quasi_live = std::all_of(fired.begin(), fired.end(), [](char f) { return f != 0; });
  r.stable = std::any_of(stable.begin(), stable.end(), [](char f) { return f != 0; });
  return r;
}

// Calls `check` with each net of ../shared/data/pnml (under a trace of its folder's name) and
// returns how many there were. A net that cannot be read is a failure.
template <typename Check>
int for_each_shipped_net(Check check) {
  int nets = 0;
  for (const auto& entry : std::filesystem::directory_iterator(kDir)) {
    if (!entry.is_directory()) continue;
    SCOPED_TRACE(entry.path().filename().string());
    const auto text = read_file(entry.path().string() + "/model.pnml");
    EXPECT_TRUE(text) << "cannot read model.pnml";
    if (!text) continue;
    check(parse(*text));
    ++nets;
  }
  return nets;
}

TEST(PtAnalysis, AgreesWithAPlainSearchOnEveryShippedNet) {
  if (!std::filesystem::is_directory(kDir)) GTEST_SKIP() << kDir << " is missing (no ../shared)";
  const int nets = for_each_shipped_net([](const PtNet& net) {
    const NaiveResult want = naive_search(net);
    const PtAnalysis got = analyse(net);
    ASSERT_TRUE(got.complete);
    EXPECT_EQ(got.states, want.states);
    EXPECT_EQ(got.edges, want.edges);
    EXPECT_EQ(got.max_tokens_in_place, want.max_in_place);
    EXPECT_EQ(got.max_tokens_per_marking, want.max_total);
    EXPECT_EQ(got.deadlock, want.deadlock);
    EXPECT_EQ(got.quasi_live, want.quasi_live);
    EXPECT_EQ(got.one_safe, want.one_safe);
    EXPECT_EQ(got.stable_marking, want.stable);
    EXPECT_TRUE(got.live_known);
  });
  EXPECT_EQ(nets, 21);
}

TEST(PtStubborn, SameDeadlockVerdictAsTheFullSearchOnEveryShippedNet) {
  if (!std::filesystem::is_directory(kDir)) GTEST_SKIP() << kDir << " is missing (no ../shared)";
  const int nets = for_each_shipped_net([](const PtNet& net) {
    PtSearchOptions full_options;
    full_options.liveness = false;
    const PtAnalysis full = analyse(net, full_options);
    ASSERT_TRUE(full.complete);
    PtSearchOptions reduced_options;
    reduced_options.stubborn = true;
    const PtAnalysis reduced = analyse(net, reduced_options);
    ASSERT_TRUE(reduced.complete);
    EXPECT_TRUE(reduced.reduced);
    EXPECT_EQ(reduced.deadlock, full.deadlock);
    EXPECT_LE(reduced.states, full.states);
  });
  EXPECT_EQ(nets, 21);
}

TEST(PtHashCompaction, FindsTheExactStatesOnEveryShippedNetAndAnswersOnlyWhatTheyProve) {
  if (!std::filesystem::is_directory(kDir)) GTEST_SKIP() << kDir << " is missing (no ../shared)";
  const int nets = for_each_shipped_net([](const PtNet& net) {
    const PtAnalysis exact = analyse(net);
    ASSERT_TRUE(exact.complete);
    PtSearchOptions o;
    o.hash_compaction = true;
    const PtAnalysis compacted = analyse(net, o);
    ASSERT_TRUE(compacted.complete);
    EXPECT_TRUE(compacted.hash_compaction);
    // With at most a few hundred thousand states a 63-bit collision is below 1e-8.
    EXPECT_LT(compacted.omission_bound, 1e-8);
    EXPECT_GT(compacted.omission_bound, 0.0);
    EXPECT_EQ(compacted.states, exact.states);
    EXPECT_EQ(compacted.edges, exact.edges);
    EXPECT_EQ(compacted.max_tokens_in_place, exact.max_tokens_in_place);
    EXPECT_EQ(compacted.max_tokens_per_marking, exact.max_tokens_per_marking);
    EXPECT_EQ(compacted.deadlock, exact.deadlock);
    // Only witnesses are answers: a FALSE that needs every state is UNKNOWN.
    const PtContestAnswers want = contest_answers(exact);
    const PtContestAnswers got = contest_answers(compacted);
    EXPECT_EQ(got.deadlock, exact.deadlock ? PtVerdict::kTrue : PtVerdict::kUnknown);
    EXPECT_EQ(got.one_safe, exact.one_safe ? PtVerdict::kUnknown : PtVerdict::kFalse);
    EXPECT_EQ(got.quasi_liveness, exact.quasi_live ? PtVerdict::kTrue : PtVerdict::kUnknown);
    EXPECT_EQ(got.stable_marking, exact.stable_marking ? PtVerdict::kUnknown : PtVerdict::kFalse);
    EXPECT_EQ(got.liveness, exact.deadlock ? want.liveness : PtVerdict::kUnknown);
  });
  EXPECT_EQ(nets, 21);
}

TEST(PtHashCompaction, RepacksLikeTheExactSearch) {
  PtSearchOptions o;
  o.hash_compaction = true;
  const PtAnalysis a = analyse(parse(counter_net(300)), o);
  ASSERT_TRUE(a.complete);
  EXPECT_EQ(a.states, 301u);
  EXPECT_GE(a.repacks, 3);
  EXPECT_EQ(contest_answers(a).deadlock, PtVerdict::kTrue);
}

TEST(PtStubborn, PhilosophersReduceAndKeepTheirDeadlock) {
  // n = 3 does not reduce (every enabled transition shares a fork with the others'); n = 10 keeps
  // 25 087 of 59 049 markings.
  for (int n = 4; n <= 10; ++n) {
    SCOPED_TRACE(n);
    PtSearchOptions o;
    o.stubborn = true;
    const PtAnalysis r = analyse(dining_philosophers(n), o);
    EXPECT_TRUE(r.complete);
    EXPECT_TRUE(r.deadlock);
    EXPECT_EQ(contest_answers(r).deadlock, PtVerdict::kTrue);
    EXPECT_EQ(contest_answers(r).liveness, PtVerdict::kUnknown);  // not an answer of a reduction
    EXPECT_LT(r.states, power_of_three(n));
  }
}

}  // namespace
}  // namespace flotilla::spn
