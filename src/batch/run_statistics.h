#pragma once
// Statistics of Monte Carlo samples (one value per run, e.g. the ITAE of each run) as the
// robustness report uses them. Definitions, for a sample x_1 … x_n and its order statistics
// x_(0) ≤ … ≤ x_(n−1):
//
//   mean        x̄ = (1/n) Σ x_i
//   std         s = sqrt(Σ (x_i − x̄)² / (n − 1))          (0 for n = 1)
//   percentile  P(p), p ∈ [0, 100]: linear interpolation between order statistics
//               (Hyndman & Fan type 7, the default of R, NumPy and Excel's PERCENTILE.INC):
//               h = (n − 1) p / 100,  P = x_(⌊h⌋) + (h − ⌊h⌋) (x_(⌊h⌋+1) − x_(⌊h⌋))
//   CVaR_α      the mean of the worst (largest) fraction 1 − α of the sample, the expected
//               shortfall of Acerbi & Tasche with the boundary sample weighted fractionally:
//               m = (1 − α) n,  CVaR_α = ( Σ_{j < ⌊m⌋} x_(n−1−j) + (m − ⌊m⌋) x_(n−1−⌊m⌋) ) / m
//               (CVaR_0.95 of 500 runs is the mean of the 25 largest; for m < 1 it is max x)
//   bootstrap   percentile bootstrap of the mean: B resamples of n values drawn with
//               replacement, index j_bk = ⌊U(key, b n + k) · n⌋ (CounterUniform, so the interval
//               is a pure function of the data and the key); the interval is
//               [P(50 (1 − level)), P(50 (1 + level))] of the B resample means (type 7)
//   Spearman    ρ = Pearson correlation of the ranks (ties get the average of their ranks);
//               NaN when n < 3 or either sample is constant
//
// Non-finite inputs are the caller's business except where stated: Summarize() and the
// functions below expect finite values.

#include <cstdint>
#include <span>
#include <vector>

namespace adrc {

struct SummaryStatistics {
  long n = 0;  ///< sample size (NaN statistics when 0)
  double mean = 0.0;
  double std = 0.0;  ///< sample standard deviation (n − 1)
  double min = 0.0;
  double p5 = 0.0, p50 = 0.0, p95 = 0.0, p99 = 0.0;
  double max = 0.0;
  double cvar95 = 0.0;  ///< CVaR at α = 0.95
};

double Mean(std::span<const double> x);
/// Sample standard deviation (n − 1 in the denominator); 0 for n = 1, NaN for n = 0.
double SampleStd(std::span<const double> x);
/// Type-7 percentile of an ascending-sorted sample, p ∈ [0, 100]; NaN for an empty sample.
double PercentileOfSorted(std::span<const double> sorted, double p);
/// CVaR_α (upper tail) of an ascending-sorted sample, α ∈ [0, 1); NaN for an empty sample.
double CvarOfSorted(std::span<const double> sorted, double alpha);
/// All of the above at once (the sample need not be sorted). NaN everywhere for n = 0.
SummaryStatistics Summarize(std::span<const double> x);

struct ConfidenceInterval {
  double low = 0.0;
  double high = 0.0;
};

/// Percentile-bootstrap interval of the mean (see the header comment); `resamples` ≥ 1,
/// `level` ∈ (0, 1). NaN bounds for an empty sample.
ConfidenceInterval BootstrapMeanCi(std::span<const double> x, std::uint64_t key,
                                   int resamples = 2000, double level = 0.95);

/// Average ranks (1-based; ties share the mean of their ranks).
std::vector<double> AverageRanks(std::span<const double> x);
/// Spearman's rank correlation of two samples of equal size (see the header comment).
double SpearmanCorrelation(std::span<const double> x, std::span<const double> y);

/// Paired comparison of a candidate against a reference on the same runs, lower is better.
/// Per run: a finite value (the run completed), +infinity (it diverged) or NaN (it did not
/// finish: excluded). Differences d_i = candidate_i − reference_i over the runs where both are
/// finite; wins over the runs where both are not NaN: the candidate wins if its value is lower
/// (a completed run beats a diverged one); ties (equal values, or both diverged) count 1/2.
struct PairedComparison {
  long n_pairs = 0;                  ///< runs with both finite (the differences)
  double mean_difference = 0.0;      ///< mean d (negative: the candidate is better)
  ConfidenceInterval ci;             ///< bootstrap interval of the mean d
  double relative_difference = 0.0;  ///< mean d / mean reference (over the same pairs)
  long n_decided = 0;                ///< runs where both finished (completed or diverged)
  long wins = 0, losses = 0, ties = 0;
  double win_fraction = 0.0;  ///< (wins + ties / 2) / n_decided
};

PairedComparison ComparePaired(std::span<const double> candidate, std::span<const double> reference,
                               std::uint64_t key, int resamples = 2000, double level = 0.95);

}  // namespace adrc
