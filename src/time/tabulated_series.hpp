#pragma once
// A smooth function of time with N components, tabulated at a uniform step over [start, end] and
// interpolated with an 8-point Lagrange polynomial (nodes k-3 .. k+4 around [t_k, t_k+1)).
//
// Why: the series that the observation model needs again and again within an epoch (TDB-TT,
// ~800 terms of eraDtdb; the IERS sub-daily EOP, ~140 sin/cos pairs) are smooth at the scale of
// minutes, so that 8 evaluations of a polynomial replace the series at a fraction of the cost.
//
// Error: for a sinusoid A sin(w t) the 8-point Lagrange remainder on the central interval is at
// most A (w h)^8 max|prod_j (u - j)| / 8! = A (w h)^8 * 43.07 / 40320 ~ 1.07e-3 A (w h)^8
// (u = 0.5, nodes -3..4). The callers state the figure for their step (force/environment.hpp).
//
// The nodes are computed lazily in blocks on first use (std::call_once per block), so that a
// provider over years (the tests' 2019..2026) costs nothing until an epoch is asked; at() is then
// thread-safe and its result does not depend on the order of the calls (a node is a pure function
// of its epoch).
#include <fmt/format.h>

#include <array>
#include <cmath>
#include <cstddef>
#include <functional>
#include <memory>
#include <mutex>
#include <vector>

#include "core/error.hpp"
#include "time/epoch.hpp"

namespace michi::time {

template <std::size_t N>
class TabulatedSeries {
 public:
  using Values = std::array<double, N>;
  using Function = std::function<Values(const Epoch&)>;
  static constexpr int kPoints = 8;
  static constexpr int kBefore = 3;  // nodes before the interval [t_k, t_k+1)

  // f is called once per node (from any thread that first needs its block). Throws Error for
  // end < start or a step that is not positive.
  TabulatedSeries(const Epoch& start, const Epoch& end, double step_s, Function f,
                  std::size_t blockNodes = 48)
      : start_(start), end_(end), step_s_(step_s), block_(blockNodes), f_(std::move(f)) {
    if (end < start) throw Error("TabulatedSeries: end is before start");
    if (!(step_s > 0.0)) throw Error(fmt::format("TabulatedSeries: step {} s is not positive", step_s));
    if (blockNodes == 0) throw Error("TabulatedSeries: empty blocks");
    first_ = start - kBefore * step_s;
    const auto intervals = static_cast<std::size_t>(std::ceil((end - start) / step_s));
    nodeCount_ = intervals + kPoints;  // kBefore before start, kPoints - kBefore after end
    blockCount_ = (nodeCount_ + block_ - 1) / block_;
    blocks_ = std::make_unique<Block[]>(blockCount_);
  }

  // Throws OutOfSpanError outside [start, end].
  Values at(const Epoch& e) const {
    if (e < start_ || e > end_)
      throw OutOfSpanError(fmt::format("tabulated series covers TAI {:.3f} .. {:.3f} s since "
                                       "J2000, asked for {:.3f}",
                                       start_.taiSeconds(), end_.taiSeconds(), e.taiSeconds()));
    const double t = (e - first_) / step_s_;
    auto k = static_cast<std::size_t>(std::floor(t));
    k = std::min<std::size_t>(k, nodeCount_ - (kPoints - kBefore));  // e == end on a node edge
    const double u = t - static_cast<double>(k);
    // Lagrange weights on the nodes -3..4 at u (in steps): w_j = prod_{m != j} (u - m) / d_j,
    // the numerators from prefix and suffix products (O(n)), d_j = prod_{m != j} (j - m) fixed.
    static constexpr std::array<double, kPoints> kDen = [] {
      std::array<double, kPoints> d{};
      for (int j = 0; j < kPoints; ++j) {
        d[j] = 1.0;
        for (int m = 0; m < kPoints; ++m)
          if (m != j) d[j] *= static_cast<double>(j - m);
      }
      return d;
    }();
    std::array<double, kPoints> pre{}, suf{};
    pre[0] = 1.0, suf[kPoints - 1] = 1.0;
    for (int j = 1; j < kPoints; ++j) pre[j] = pre[j - 1] * (u - (j - 1 - kBefore));
    for (int j = kPoints - 2; j >= 0; --j) suf[j] = suf[j + 1] * (u - (j + 1 - kBefore));
    Values out{};
    for (int j = 0; j < kPoints; ++j) {
      const double w = pre[j] * suf[j] / kDen[j];
      const Values& v = node(k - kBefore + static_cast<std::size_t>(j));
      for (std::size_t c = 0; c < N; ++c) out[c] += w * v[c];
    }
    return out;
  }

  const Epoch& start() const { return start_; }
  const Epoch& end() const { return end_; }
  double step_s() const { return step_s_; }

 private:
  struct Block {
    std::once_flag once;
    std::vector<Values> nodes;
  };

  const Values& node(std::size_t i) const {
    Block& b = blocks_[i / block_];
    std::call_once(b.once, [&] {
      const std::size_t first = (i / block_) * block_;
      const std::size_t n = std::min(block_, nodeCount_ - first);
      b.nodes.reserve(n);
      for (std::size_t j = 0; j < n; ++j)
        b.nodes.push_back(f_(first_ + static_cast<double>(first + j) * step_s_));
    });
    return b.nodes[i % block_];
  }

  Epoch start_, end_, first_;
  double step_s_;
  std::size_t block_, nodeCount_ = 0, blockCount_ = 0;
  Function f_;
  std::unique_ptr<Block[]> blocks_;
};

}  // namespace michi::time
