// Order statistics and text histograms of per-tick timings (`rocketsim bench`, docs/performance.md).
#pragma once

#include <cstddef>
#include <string>
#include <vector>

namespace rocket::sim::bench {

// q-quantile (0 <= q <= 1) of `sorted` (ascending, non-empty) by linear interpolation between the two
// closest ranks: position (n - 1) q (the "type 7" definition; q = 0.5 is the usual median). NaN when empty.
double quantile_sorted(const std::vector<double>& sorted, double q);

// min / median / p99 / p99.9 / max / mean of a sample (any order). All NaN (count 0) when empty.
struct Summary {
  std::size_t count = 0;
  double min = 0.0;
  double median = 0.0;
  double p99 = 0.0;
  double p999 = 0.0;
  double max = 0.0;
  double mean = 0.0;
};
Summary summarize(std::vector<double> values);

// Counts of a sample in bins [edges[i], edges[i+1]); values below edges.front() go to `below`, values at or
// above edges.back() to `above`. edges: strictly increasing, at least two.
struct Histogram {
  std::vector<double> edges;         // bins.size() + 1 edges
  std::vector<std::size_t> bins;     // count per bin
  std::size_t below = 0;             // < edges.front()
  std::size_t above = 0;             // >= edges.back()
  std::size_t total() const;
};
Histogram histogram(const std::vector<double>& values, const std::vector<double>& edges);

// 1-2-5 edges per decade covering [lo, hi] (lo > 0): e.g. lo = 3, hi = 40 -> 2, 5, 10, 20, 50.
std::vector<double> decade_edges_125(double lo, double hi);

// One line per bin from the first to the last non-empty one: "[  100,   200) us  12345  ######".
// `unit` names the values' unit; bar length is proportional to the count, `width` characters at most
// (a non-zero count has at least one '#').
std::string format_histogram(const Histogram& h, const std::string& unit, int width = 50);

}  // namespace rocket::sim::bench
