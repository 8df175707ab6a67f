#include "src/batch/run_statistics.h"

#include <algorithm>
#include <cmath>
#include <limits>
#include <numeric>

#include "src/sim/counter_random.h"

namespace adrc {

namespace {
constexpr double kNaN = std::numeric_limits<double>::quiet_NaN();
}  // namespace

double Mean(std::span<const double> x) {
  if (x.empty()) return kNaN;
  double s = 0.0;
  for (double v : x) s += v;
  return s / static_cast<double>(x.size());
}

double SampleStd(std::span<const double> x) {
  if (x.empty()) return kNaN;
  if (x.size() == 1) return 0.0;
  const double m = Mean(x);
  double ss = 0.0;
  for (double v : x) ss += (v - m) * (v - m);
  return std::sqrt(ss / static_cast<double>(x.size() - 1));
}

double PercentileOfSorted(std::span<const double> sorted, double p) {
  if (sorted.empty()) return kNaN;
  const double h = static_cast<double>(sorted.size() - 1) * std::clamp(p, 0.0, 100.0) / 100.0;
  const std::size_t lo = static_cast<std::size_t>(std::floor(h));
  if (lo + 1 >= sorted.size()) return sorted.back();
  const double frac = h - static_cast<double>(lo);
  return sorted[lo] + frac * (sorted[lo + 1] - sorted[lo]);
}

double CvarOfSorted(std::span<const double> sorted, double alpha) {
  if (sorted.empty()) return kNaN;
  const std::size_t n = sorted.size();
  const double m = (1.0 - alpha) * static_cast<double>(n);
  // Guard against m = 25.000000000000004 for (1 − 0.95) · 500.
  const double m_round = std::round(m);
  const double mm = std::abs(m - m_round) < 1e-9 * std::max(1.0, m) ? m_round : m;
  const std::size_t whole = std::min(n, static_cast<std::size_t>(std::floor(mm)));
  const double frac = mm - static_cast<double>(whole);
  if (whole == 0) return sorted.back();
  double s = 0.0;
  for (std::size_t j = 0; j < whole; ++j) s += sorted[n - 1 - j];
  if (frac > 0.0 && whole < n) s += frac * sorted[n - 1 - whole];
  return s / (static_cast<double>(whole) + (whole < n ? frac : 0.0));
}

SummaryStatistics Summarize(std::span<const double> x) {
  SummaryStatistics s;
  s.n = static_cast<long>(x.size());
  if (x.empty()) {
    s.mean = s.std = s.min = s.p5 = s.p50 = s.p95 = s.p99 = s.max = s.cvar95 = kNaN;
    return s;
  }
  std::vector<double> sorted(x.begin(), x.end());
  std::sort(sorted.begin(), sorted.end());
  s.mean = Mean(x);
  s.std = SampleStd(x);
  s.min = sorted.front();
  s.p5 = PercentileOfSorted(sorted, 5);
  s.p50 = PercentileOfSorted(sorted, 50);
  s.p95 = PercentileOfSorted(sorted, 95);
  s.p99 = PercentileOfSorted(sorted, 99);
  s.max = sorted.back();
  s.cvar95 = CvarOfSorted(sorted, 0.95);
  return s;
}

ConfidenceInterval BootstrapMeanCi(std::span<const double> x, std::uint64_t key, int resamples,
                                   double level) {
  if (x.empty() || resamples < 1) return {kNaN, kNaN};
  const std::size_t n = x.size();
  std::vector<double> means(static_cast<std::size_t>(resamples));
  for (int b = 0; b < resamples; ++b) {
    double s = 0.0;
    for (std::size_t k = 0; k < n; ++k) {
      const std::uint64_t draw = static_cast<std::uint64_t>(b) * n + k;
      std::size_t j = static_cast<std::size_t>(CounterUniform(key, draw) * static_cast<double>(n));
      if (j >= n) j = n - 1;
      s += x[j];
    }
    means[static_cast<std::size_t>(b)] = s / static_cast<double>(n);
  }
  std::sort(means.begin(), means.end());
  return {PercentileOfSorted(means, 50.0 * (1.0 - level)),
          PercentileOfSorted(means, 50.0 * (1.0 + level))};
}

std::vector<double> AverageRanks(std::span<const double> x) {
  const std::size_t n = x.size();
  std::vector<std::size_t> order(n);
  std::iota(order.begin(), order.end(), 0);
  std::stable_sort(order.begin(), order.end(),
                   [&](std::size_t a, std::size_t b) { return x[a] < x[b]; });
  std::vector<double> rank(n);
  for (std::size_t i = 0; i < n;) {
    std::size_t j = i;
    while (j + 1 < n && x[order[j + 1]] == x[order[i]]) ++j;
    const double r = 0.5 * static_cast<double>(i + j) + 1.0;  // mean of ranks i+1 … j+1
    for (std::size_t k = i; k <= j; ++k) rank[order[k]] = r;
    i = j + 1;
  }
  return rank;
}

double SpearmanCorrelation(std::span<const double> x, std::span<const double> y) {
  if (x.size() != y.size() || x.size() < 3) return kNaN;
  const std::vector<double> rx = AverageRanks(x), ry = AverageRanks(y);
  const double mx = Mean(rx), my = Mean(ry);
  double sxy = 0.0, sxx = 0.0, syy = 0.0;
  for (std::size_t i = 0; i < rx.size(); ++i) {
    sxy += (rx[i] - mx) * (ry[i] - my);
    sxx += (rx[i] - mx) * (rx[i] - mx);
    syy += (ry[i] - my) * (ry[i] - my);
  }
  if (sxx <= 0.0 || syy <= 0.0) return kNaN;
  return sxy / std::sqrt(sxx * syy);
}

PairedComparison ComparePaired(std::span<const double> candidate, std::span<const double> reference,
                               std::uint64_t key, int resamples, double level) {
  PairedComparison out;
  const std::size_t n = std::min(candidate.size(), reference.size());
  std::vector<double> d;
  d.reserve(n);
  double ref_sum = 0.0;
  for (std::size_t i = 0; i < n; ++i) {
    const double a = candidate[i], b = reference[i];
    if (std::isnan(a) || std::isnan(b)) continue;
    ++out.n_decided;
    if (a < b) {
      ++out.wins;
    } else if (b < a) {
      ++out.losses;
    } else {
      ++out.ties;  // equal, or both diverged (+inf)
    }
    if (std::isfinite(a) && std::isfinite(b)) {
      d.push_back(a - b);
      ref_sum += b;
    }
  }
  out.n_pairs = static_cast<long>(d.size());
  out.mean_difference = Mean(d);
  out.ci = BootstrapMeanCi(d, key, resamples, level);
  out.relative_difference = d.empty() || ref_sum == 0.0
                                ? kNaN
                                : out.mean_difference / (ref_sum / static_cast<double>(d.size()));
  out.win_fraction = out.n_decided == 0
                         ? kNaN
                         : (static_cast<double>(out.wins) + 0.5 * static_cast<double>(out.ties)) /
                               static_cast<double>(out.n_decided);
  return out;
}

}  // namespace adrc
