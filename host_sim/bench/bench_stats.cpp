#include "host_sim/bench/bench_stats.hpp"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <limits>
#include <numeric>
#include <stdexcept>

namespace rocket::sim::bench {

double quantile_sorted(const std::vector<double>& sorted, double q) {
  if (sorted.empty()) return std::numeric_limits<double>::quiet_NaN();
  const double qc = std::clamp(q, 0.0, 1.0);
  const double pos = static_cast<double>(sorted.size() - 1) * qc;
  const auto lo = static_cast<std::size_t>(std::floor(pos));
  const std::size_t hi = std::min(lo + 1, sorted.size() - 1);
  const double f = pos - static_cast<double>(lo);
  return sorted[lo] + f * (sorted[hi] - sorted[lo]);
}

Summary summarize(std::vector<double> values) {
  Summary s;
  s.count = values.size();
  if (values.empty()) {
    const double nan = std::numeric_limits<double>::quiet_NaN();
    s.min = s.median = s.p99 = s.p999 = s.max = s.mean = nan;
    return s;
  }
  std::sort(values.begin(), values.end());
  s.min = values.front();
  s.max = values.back();
  s.median = quantile_sorted(values, 0.5);
  s.p99 = quantile_sorted(values, 0.99);
  s.p999 = quantile_sorted(values, 0.999);
  s.mean = std::accumulate(values.begin(), values.end(), 0.0) / static_cast<double>(values.size());
  return s;
}

std::size_t Histogram::total() const {
  return std::accumulate(bins.begin(), bins.end(), below + above);
}

Histogram histogram(const std::vector<double>& values, const std::vector<double>& edges) {
  if (edges.size() < 2) throw std::invalid_argument("histogram: need at least two edges");
  for (std::size_t i = 1; i < edges.size(); ++i) {
    if (!(edges[i] > edges[i - 1])) throw std::invalid_argument("histogram: edges must increase strictly");
  }
  Histogram h;
  h.edges = edges;
  h.bins.assign(edges.size() - 1, 0);
  for (const double v : values) {
    if (v < edges.front()) {
      ++h.below;
    } else if (!(v < edges.back())) {
      ++h.above;  // also NaN
    } else {
      // First edge > v, minus one: the bin whose [lo, hi) holds v.
      const auto it = std::upper_bound(edges.begin(), edges.end(), v);
      ++h.bins[static_cast<std::size_t>(it - edges.begin()) - 1];
    }
  }
  return h;
}

std::vector<double> decade_edges_125(double lo, double hi) {
  if (!(lo > 0.0) || !(hi >= lo) || !std::isfinite(hi)) {
    throw std::invalid_argument("decade_edges_125: need 0 < lo <= hi < inf");
  }
  std::vector<double> edges;
  double decade = std::pow(10.0, std::floor(std::log10(lo)));
  // Largest 1-2-5 edge <= lo first, then up to the first edge > hi.
  for (;;) {
    for (const double m : {1.0, 2.0, 5.0}) {
      const double e = m * decade;
      if (e <= lo) {
        edges.assign(1, e);
      } else {
        edges.push_back(e);
        if (e > hi) return edges;
      }
    }
    decade *= 10.0;
  }
}

std::string format_histogram(const Histogram& h, const std::string& unit, int width) {
  std::size_t first = h.bins.size();
  std::size_t last = 0;
  std::size_t peak = std::max(h.below, h.above);
  for (std::size_t i = 0; i < h.bins.size(); ++i) {
    if (h.bins[i] > 0) {
      first = std::min(first, i);
      last = i;
      peak = std::max(peak, h.bins[i]);
    }
  }
  const auto bar = [&](std::size_t n) {
    if (n == 0 || peak == 0) return std::string();
    const auto len = static_cast<std::size_t>(
        std::ceil(static_cast<double>(width) * static_cast<double>(n) / static_cast<double>(peak)));
    return std::string(std::max<std::size_t>(len, 1), '#');
  };
  std::string out;
  char line[160];
  if (h.below > 0) {
    std::snprintf(line, sizeof line, "[%9s, %9.6g) %s %9zu  ", "-inf", h.edges.front(), unit.c_str(), h.below);
    out += line + bar(h.below) + "\n";
  }
  for (std::size_t i = first; i <= last && i < h.bins.size(); ++i) {
    std::snprintf(line, sizeof line, "[%9.6g, %9.6g) %s %9zu  ", h.edges[i], h.edges[i + 1], unit.c_str(),
                  h.bins[i]);
    out += line + bar(h.bins[i]) + "\n";
  }
  if (h.above > 0) {
    std::snprintf(line, sizeof line, "[%9.6g, %9s) %s %9zu  ", h.edges.back(), "inf", unit.c_str(), h.above);
    out += line + bar(h.above) + "\n";
  }
  return out;
}

}  // namespace rocket::sim::bench
