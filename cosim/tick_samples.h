#pragma once
/// @file
/// Values stamped with a tick, collected while a log is read and matched by tick after it: the
/// analyzers' truth and reference series. Appended in arrival order (no hash, no node per
/// sample) and sorted once; a tick met twice keeps its last value, as a map assigned in arrival
/// order would.

#include <algorithm>
#include <cstdint>
#include <utility>
#include <vector>

namespace aerocosim {

template <typename Value>
class TickSamples {
 public:
  using Sample = std::pair<int64_t, Value>;

  void add(int64_t tick, const Value& value) {
    if (!samples_.empty() && tick <= samples_.back().first) sorted_ = false;
    samples_.push_back({tick, value});
  }
  bool empty() const { return samples_.empty(); }

  /// The samples in tick order, each tick once (the last value it was given).
  const std::vector<Sample>& byTick() {
    if (!sorted_) {
      std::stable_sort(samples_.begin(), samples_.end(),
                       [](const Sample& a, const Sample& b) { return a.first < b.first; });
      std::vector<Sample> unique;
      unique.reserve(samples_.size());
      for (const Sample& s : samples_) {
        if (!unique.empty() && unique.back().first == s.first)
          unique.back() = s;
        else
          unique.push_back(s);
      }
      samples_ = std::move(unique);
      sorted_ = true;
    }
    return samples_;
  }

 private:
  std::vector<Sample> samples_;
  bool sorted_ = true;  // in tick order, each tick once
};

/// Calls f(tick, a_value, b_value) for each tick both hold, in tick order.
template <typename A, typename B, typename F>
void forEachCommonTick(TickSamples<A>& a, TickSamples<B>& b, F f) {
  const auto& as = a.byTick();
  const auto& bs = b.byTick();
  auto ia = as.begin();
  auto ib = bs.begin();
  while (ia != as.end() && ib != bs.end()) {
    if (ia->first < ib->first)
      ++ia;
    else if (ib->first < ia->first)
      ++ib;
    else {
      f(ia->first, ia->second, ib->second);
      ++ia;
      ++ib;
    }
  }
}

}  // namespace aerocosim
