// Explicit-state reachability of P/T nets: breadth-first over packed markings (the store is the
// queue), enabling kept incrementally from one expanded marking to the next (only the places whose
// bits differ are looked at), optional stubborn sets; then Liveness by bottom SCCs when needed.
#include <algorithm>
#include <bit>
#include <limits>
#include <memory>
#include <type_traits>

#include "engine/spn/pt_compiled_net.h"
#include "engine/spn/pt_liveness.h"
#include "engine/spn/pt_marking_layout.h"
#include "engine/spn/pt_net.h"
#include "engine/spn/pt_state_store.h"
#include "engine/spn/pt_stubborn.h"

namespace flotilla::spn {
namespace {

constexpr int kMaxPlaceBits = 31;           // token counts are ints
constexpr std::uint64_t kBatchStates = 64;  // states expanded before their successors are looked up

// Store: PtStateStore (exact) or PtHashCompactedStore (hash compaction).
template <class Store>
class Explorer {
 public:
  Explorer(const PtNet& net, const PtSearchOptions& options)
      : net_(compile_pt_net(net)), options_(options), stubborn_(net_) {
    std::vector<int> bits;
    for (int v : net_.initial) bits.push_back(PtMarkingLayout::bits_for(v));
    layout_ = std::make_unique<PtMarkingLayout>(bits);
    store_ = std::make_unique<Store>(layout_->bytes(), layout_->words());
    const auto np = static_cast<std::size_t>(net_.places);
    m_.assign(np, 0);
    unsatisfied_.assign(static_cast<std::size_t>(net_.transitions), 0);
    enabled_.assign(bit_words(), 0);
    fired_.assign(bit_words(), 0);
    stable_.assign(np, 1);
  }

  PtAnalysis run() {
    PtAnalysis r;
    r.reduced = options_.stubborn;
    r.hash_compaction = kCompacted;
    for (int v : net_.initial) max_in_place_ = std::max(max_in_place_, v);
    std::vector<std::uint64_t> init(static_cast<std::size_t>(layout_->words()));
    layout_->pack(net_.initial.data(), init.data());
    store_->insert(init.data());
    const std::uint64_t cap = std::min(options_.max_states, Store::kMaxStates);
    reset_incremental();
    pack_deltas();
    bool complete = true;
    std::uint64_t s = 0;
    std::uint64_t next_progress = 0;
    while (s < store_->size()) {
      if (options_.stop && options_.stop->requested()) {
        r.interrupted = true;
        complete = false;
        break;
      }
      if (s >= next_progress && options_.progress) {
        options_.progress({store_->size(), s, edges_, store_->bytes()});
        next_progress = s + 0x10000;
      }
      const std::uint64_t end = std::min(s + kBatchStates, store_->size());
      const Expansion e = expand(s, end, cap);
      if (e == Expansion::kRepacked) continue;  // expand the batch again in the wider layout
      if (e == Expansion::kTooManyTokens) {
        complete = false;
        break;
      }
      if (e == Expansion::kHitMaxStates) complete = false;
      s = end;
    }
    r.complete = complete;
    r.states = store_->size();
    r.edges = edges_;
    r.max_tokens_in_place = max_in_place_;
    r.max_tokens_per_marking = max_total_;
    r.deadlock = deadlock_;
    r.one_safe = max_in_place_ <= 1;
    r.stable_marking = std::any_of(stable_.begin(), stable_.end(), [](char f) { return f != 0; });
    r.quasi_live = true;
    for (int t = 0; t < net_.transitions; ++t) r.quasi_live = r.quasi_live && test(fired_, t);
    r.state_bytes = layout_->bytes();
    r.store_bytes = store_->bytes();
    r.repacks = repacks_;
    if constexpr (kCompacted) r.omission_bound = store_->omission_bound();
    if (net_.transitions > 0 && (r.deadlock || !r.quasi_live)) {
      r.live = false;  // a deadlock is a bottom SCC enabling nothing; a dead transition is dead
      // (a dead transition needs the whole state space, which hash compaction may have missed)
      r.live_known = !r.reduced && (r.deadlock || (r.complete && !kCompacted));
    } else if (r.complete && !r.reduced && options_.liveness && !kCompacted) {
      if constexpr (!kCompacted) {
        const auto live =
            live_by_bottom_sccs(net_, *layout_, *store_, options_.stop, &r.liveness_bytes);
        r.live_known = live.has_value();
        r.live = live.value_or(false);
        r.interrupted = r.interrupted || !live;
      }
    }
    return r;
  }

 private:
  enum class Expansion { kDone, kHitMaxStates, kRepacked, kTooManyTokens };
  static constexpr bool kCompacted = std::is_same_v<Store, PtHashCompactedStore>;

  std::size_t bit_words() const { return (static_cast<std::size_t>(net_.transitions) + 63) / 64; }
  static bool test(const std::vector<std::uint64_t>& b, int i) {
    return ((b[static_cast<std::size_t>(i) >> 6] >> (i & 63)) & 1) != 0;
  }

  // A transition's effect on the packed words: no field of a firing's result leaves its range
  // (consumption cannot go below zero, production is checked against the field first), so no
  // carry or borrow crosses a field and the successor is each word plus a constant (wrapping).
  void pack_deltas() {
    const auto words = static_cast<std::size_t>(layout_->words());
    packed_delta_.assign(static_cast<std::size_t>(net_.transitions) * words, 0);
    growing_.assign(static_cast<std::size_t>(net_.transitions), {});
    for (std::size_t t = 0; t < growing_.size(); ++t) {
      for (auto [p, d] : net_.delta[t]) {
        const PtMarkingLayout::Field& f = layout_->field(p);
        packed_delta_[t * words + f.word] += static_cast<std::uint64_t>(std::int64_t{d}) << f.shift;
        if (d > 0) growing_[t].emplace_back(p, d);
      }
    }
  }

  // Back to the all-zero marking, from which the next expanded marking is a diff like any other.
  void reset_incremental() {
    std::fill(m_.begin(), m_.end(), 0);
    std::fill(enabled_.begin(), enabled_.end(), 0);
    for (int t = 0; t < net_.transitions; ++t) {
      const auto n = net_.pre[static_cast<std::size_t>(t)].size();
      unsatisfied_[static_cast<std::size_t>(t)] = static_cast<int>(n);
      if (n == 0) enabled_[static_cast<std::size_t>(t) >> 6] |= std::uint64_t{1} << (t & 63);
    }
    total_ = 0;
    previous_.assign(static_cast<std::size_t>(layout_->words()), 0);
    current_.assign(previous_.size(), 0);
  }

  // Place p goes from m_[p] to v: the transitions that consume from p may change enabling.
  void update_place(int p, int v) {
    const auto pi = static_cast<std::size_t>(p);
    const int old = m_[pi];
    for (auto [t, w] : net_.consumers[pi]) {
      const bool was = old >= w;
      const bool now = v >= w;
      if (was == now) continue;
      const auto ti = static_cast<std::size_t>(t);
      unsatisfied_[ti] += was ? 1 : -1;
      const std::uint64_t bit = std::uint64_t{1} << (t & 63);
      if (unsatisfied_[ti] == 0) {
        enabled_[ti >> 6] |= bit;
      } else {
        enabled_[ti >> 6] &= ~bit;
      }
    }
    total_ += v - old;
    m_[pi] = v;
    max_in_place_ = std::max(max_in_place_, v);
    if (v != net_.initial[pi]) stable_[pi] = 0;
  }

  // Brings m_, enabling and the statistics from previous_ to current_ (both packed).
  void apply_diff() {
    for (int i = 0; i < layout_->words(); ++i) {
      std::uint64_t x =
          previous_[static_cast<std::size_t>(i)] ^ current_[static_cast<std::size_t>(i)];
      while (x != 0) {
        const int p = layout_->place_at_bit(i, std::countr_zero(x));
        const PtMarkingLayout::Field& f = layout_->field(p);
        x &= ~(f.mask << f.shift);
        update_place(p, layout_->get(current_.data(), p));
      }
    }
    max_total_ = std::max(max_total_, total_);
  }

  // Expands states [first, last): their successors are made and hashed first, state after
  // state (enabling is incremental from one to the next), so that the hash-table look-ups of the
  // whole batch overlap; then they are looked up and inserted in the order a one-at-a-time search
  // would insert them (the same state numbers).
  Expansion expand(std::uint64_t first, std::uint64_t last, std::uint64_t cap) {
    const auto words = static_cast<std::size_t>(layout_->words());
    hashes_.clear();
    for (std::uint64_t s = first; s < last; ++s) {
      store_->load(s, current_.data());
      apply_diff();
      previous_.swap(current_);  // previous_ is now this state's marking
      transitions_.clear();
      for (std::size_t i = 0; i < enabled_.size(); ++i) {
        std::uint64_t x = enabled_[i];
        fired_[i] |= x;
        while (x != 0) {
          transitions_.push_back(static_cast<int>(i * 64) + std::countr_zero(x));
          x &= x - 1;
        }
      }
      if (transitions_.empty()) deadlock_ = true;
      const std::vector<int>& fire = options_.stubborn && !transitions_.empty()
                                         ? stubborn_.choose(m_.data(), transitions_)
                                         : transitions_;
      for (int t : fire) {
        const auto ti = static_cast<std::size_t>(t);
        for (auto [p, d] : growing_[ti]) {
          const std::int64_t v = std::int64_t{m_[static_cast<std::size_t>(p)]} + d;
          if (static_cast<std::uint64_t>(v) > layout_->max_value(p)) {
            return widen(p, v) ? Expansion::kRepacked : Expansion::kTooManyTokens;
          }
        }
        const std::size_t at = hashes_.size() * words;
        if (batch_.size() < at + words) batch_.resize(2 * (at + words));
        std::uint64_t* next = batch_.data() + at;
        const std::uint64_t* add = packed_delta_.data() + ti * words;
        for (std::size_t i = 0; i < words; ++i) next[i] = previous_[i] + add[i];
        hashes_.push_back(Store::hash(next, layout_->words()));
      }
    }
    // A software pipeline: the slot of successor k + 2d is fetched and the marking named by the
    // slot of k + d while k is looked up, so that about 2d misses are in flight at any time
    // without prefetching more than the caches keep.
    constexpr std::size_t kAhead = 8;
    const std::size_t n = hashes_.size();
    for (std::size_t k = 0; k < std::min(n, 2 * kAhead); ++k) store_->prefetch_slot(hashes_[k]);
    for (std::size_t k = 0; k < std::min(n, kAhead); ++k) store_->prefetch_candidate(hashes_[k]);
    bool hit_max = false;
    for (std::size_t k = 0; k < n; ++k) {
      if (k + 2 * kAhead < n) store_->prefetch_slot(hashes_[k + 2 * kAhead]);
      if (k + kAhead < n) store_->prefetch_candidate(hashes_[k + kAhead]);
      const std::uint64_t* next = batch_.data() + k * words;
      if (store_->size() >= cap) {
        if (!store_->contains(next)) {
          hit_max = true;
          continue;
        }
      } else {
        store_->insert(next, hashes_[k]);
      }
      ++edges_;
    }
    return hit_max ? Expansion::kHitMaxStates : Expansion::kDone;
  }

  // Place p needs `v` tokens: give it more bits and re-pack every stored marking (state numbers
  // stay, so the breadth-first order goes on). False past kMaxPlaceBits.
  bool widen(int p, std::int64_t v) {
    if (v > std::numeric_limits<int>::max()) return false;
    std::vector<int> bits = layout_->bits();
    const auto pi = static_cast<std::size_t>(p);
    bits[pi] = std::min(kMaxPlaceBits, PtMarkingLayout::bits_for(static_cast<int>(v)) + 1);
    auto layout = std::make_unique<PtMarkingLayout>(bits);
    auto store = std::make_unique<Store>(layout->bytes(), layout->words());
    std::vector<std::uint64_t> old_words(static_cast<std::size_t>(layout_->words()));
    std::vector<std::uint64_t> new_words(static_cast<std::size_t>(layout->words()));
    std::vector<int> marking(m_.size());
    for (std::uint64_t i = 0; i < store_->size(); ++i) {
      store_->load(i, old_words.data());
      layout_->unpack(old_words.data(), marking.data());
      layout->pack(marking.data(), new_words.data());
      store->insert(new_words.data());
    }
    layout_ = std::move(layout);
    store_ = std::move(store);
    ++repacks_;
    reset_incremental();  // the statistics stay; enabling restarts from the zero marking
    pack_deltas();
    return true;
  }

  PtCompiledNet net_;
  PtSearchOptions options_;
  PtStubbornSets stubborn_;
  std::unique_ptr<PtMarkingLayout> layout_;
  std::unique_ptr<Store> store_;
  std::vector<std::uint64_t> previous_, current_, batch_, hashes_;
  std::vector<std::uint64_t> packed_delta_;   // per transition, words() constants
  std::vector<PtCompiledNet::Arcs> growing_;  // per transition: (place, delta > 0)
  std::vector<int> m_, unsatisfied_, transitions_;
  std::vector<std::uint64_t> enabled_, fired_;
  std::vector<char> stable_;
  std::int64_t total_ = 0;
  int max_in_place_ = 0;
  std::int64_t max_total_ = 0;
  bool deadlock_ = false;
  std::uint64_t edges_ = 0;
  int repacks_ = 0;
};

}  // namespace

PtAnalysis analyse(const PtNet& net, const PtSearchOptions& options) {
  if (options.hash_compaction) return Explorer<PtHashCompactedStore>(net, options).run();
  return Explorer<PtStateStore>(net, options).run();
}

PtAnalysis analyse(const PtNet& net, std::uint64_t max_states) {
  PtSearchOptions options;
  options.max_states = max_states;
  return analyse(net, options);
}

PtContestAnswers contest_answers(const PtAnalysis& a) {
  auto known = [](bool value) { return value ? PtVerdict::kTrue : PtVerdict::kFalse; };
  PtContestAnswers c;
  if (a.reduced) {
    // Only the deadlock verdict survives the reduction.
    c.deadlock = a.deadlock
                     ? PtVerdict::kTrue
                     : (a.complete && !a.hash_compaction ? PtVerdict::kFalse : PtVerdict::kUnknown);
    return c;
  }
  if (a.complete && !a.hash_compaction) {
    c.deadlock = known(a.deadlock);
    c.one_safe = known(a.one_safe);
    c.quasi_liveness = known(a.quasi_live);
    c.stable_marking = known(a.stable_marking);
  } else {
    // Only what a part of the state space can prove: a witness that was found (every marking
    // stored was reached, with hash compaction too, which may only have missed some).
    if (a.deadlock) c.deadlock = PtVerdict::kTrue;
    if (!a.one_safe) c.one_safe = PtVerdict::kFalse;
    if (a.quasi_live) c.quasi_liveness = PtVerdict::kTrue;
    if (!a.stable_marking) c.stable_marking = PtVerdict::kFalse;
  }
  if (a.live_known) c.liveness = known(a.live);
  return c;
}

const char* verdict_name(PtVerdict v) {
  switch (v) {
    case PtVerdict::kTrue:
      return "TRUE";
    case PtVerdict::kFalse:
      return "FALSE";
    case PtVerdict::kUnknown:
      break;
  }
  return "UNKNOWN";
}

}  // namespace flotilla::spn
