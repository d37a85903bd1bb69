// Statistics over a comparison's cells: summaries per variant and the Psi-vs-outcome correlation.
#include <algorithm>
#include <cmath>
#include <limits>
#include <numeric>
#include <optional>

#include "graspkit/comparison/comparison_report.hpp"

namespace graspkit {
namespace {

constexpr double kNaN = std::numeric_limits<double>::quiet_NaN();

double quantile(const std::vector<double>& sorted, double q) {
  // Linear interpolation between order statistics (type 7, numpy's default).
  const double h = q * static_cast<double>(sorted.size() - 1);
  const std::size_t lo = static_cast<std::size_t>(std::floor(h));
  const std::size_t hi = std::min(lo + 1, sorted.size() - 1);
  return sorted[lo] + (h - static_cast<double>(lo)) * (sorted[hi] - sorted[lo]);
}

double pearson(const std::vector<double>& x, const std::vector<double>& y) {
  const double n = static_cast<double>(x.size());
  const double mx = std::accumulate(x.begin(), x.end(), 0.0) / n;
  const double my = std::accumulate(y.begin(), y.end(), 0.0) / n;
  double sxy = 0, sxx = 0, syy = 0;
  for (std::size_t i = 0; i < x.size(); ++i) {
    sxy += (x[i] - mx) * (y[i] - my);
    sxx += (x[i] - mx) * (x[i] - mx);
    syy += (y[i] - my) * (y[i] - my);
  }
  return sxx > 0 && syy > 0 ? sxy / std::sqrt(sxx * syy) : kNaN;
}

// Ranks with ties given their mean rank, as Spearman's coefficient needs.
std::vector<double> ranks(const std::vector<double>& v) {
  std::vector<std::size_t> order(v.size());
  std::iota(order.begin(), order.end(), 0);
  std::sort(order.begin(), order.end(), [&](std::size_t a, std::size_t b) { return v[a] < v[b]; });
  std::vector<double> r(v.size());
  for (std::size_t i = 0; i < order.size();) {
    std::size_t j = i;
    while (j + 1 < order.size() && v[order[j + 1]] == v[order[i]]) ++j;
    const double mean_rank = 0.5 * static_cast<double>(i + j) + 1.0;
    for (std::size_t k = i; k <= j; ++k) r[order[k]] = mean_rank;
    i = j + 1;
  }
  return r;
}

}  // namespace

Summary summarize(std::vector<double> values) {
  std::erase_if(values, [](double v) { return !std::isfinite(v); });
  Summary s;
  s.count = values.size();
  if (values.empty()) {
    s.median = s.min = s.max = s.q1 = s.q3 = kNaN;
    return s;
  }
  std::sort(values.begin(), values.end());
  s.min = values.front();
  s.max = values.back();
  s.median = quantile(values, 0.5);
  s.q1 = quantile(values, 0.25);
  s.q3 = quantile(values, 0.75);
  return s;
}

Correlation correlate(const std::vector<std::vector<double>>& x,
                      const std::vector<std::vector<double>>& y) {
  Correlation c;
  std::vector<double> xs, ys;
  std::size_t agree = 0;
  for (std::size_t p = 0; p < x.size(); ++p) {
    for (std::size_t v = 0; v < x[p].size(); ++v) {
      if (!std::isfinite(x[p][v]) || !std::isfinite(y[p][v])) continue;
      xs.push_back(x[p][v]);
      ys.push_back(y[p][v]);
      for (std::size_t w = v + 1; w < x[p].size(); ++w) {
        if (!std::isfinite(x[p][w]) || !std::isfinite(y[p][w])) continue;
        const double dx = x[p][w] - x[p][v], dy = y[p][w] - y[p][v];
        if (dx == 0.0 || dy == 0.0) continue;
        ++c.pairs;
        agree += (dx > 0) == (dy > 0) ? 1 : 0;
      }
    }
  }
  c.n = xs.size();
  c.pearson = c.n >= 3 ? pearson(xs, ys) : kNaN;
  c.spearman = c.n >= 3 ? pearson(ranks(xs), ranks(ys)) : kNaN;
  c.concordance = c.pairs ? static_cast<double>(agree) / static_cast<double>(c.pairs) : kNaN;
  return c;
}

std::vector<std::vector<double>> common_subset(std::vector<std::vector<double>> values) {
  for (std::vector<double>& row : values) {
    if (!std::all_of(row.begin(), row.end(), [](double v) { return std::isfinite(v); })) {
      std::fill(row.begin(), row.end(), kNaN);
    }
  }
  return values;
}

std::size_t common_count(const std::vector<std::vector<double>>& values) {
  return static_cast<std::size_t>(
      std::count_if(values.begin(), values.end(), [](const std::vector<double>& row) {
        return !row.empty() &&
               std::all_of(row.begin(), row.end(), [](double v) { return std::isfinite(v); });
      }));
}

std::vector<std::vector<double>> primary_values(const ComparisonResult& result,
                                                std::size_t measure) {
  const std::size_t P = result.spec.problems.size(), V = result.spec.variants.size();
  std::vector<std::vector<double>> out(P, std::vector<double>(V, kNaN));
  for (std::size_t p = 0; p < P; ++p) {
    for (std::size_t v = 0; v < V; ++v) {
      const CellResult& c = result.cell(p, v);
      if (!c.done || measure >= c.measures.size()) continue;
      const MeasureValue& m = c.measures[measure];
      const auto it = m.scalars.find(m.primary);
      if (m.status == StageStatus::kOk && it != m.scalars.end()) out[p][v] = it->second;
    }
  }
  return out;
}

std::vector<std::vector<double>> hold_rates(const ComparisonResult& result) {
  const std::size_t P = result.spec.problems.size(), V = result.spec.variants.size();
  std::vector<std::vector<double>> out(P, std::vector<double>(V, kNaN));
  for (std::size_t p = 0; p < P; ++p) {
    for (std::size_t v = 0; v < V; ++v) {
      const CellResult& c = result.cell(p, v);
      if (c.done && c.sim_runs > 0) {
        out[p][v] = static_cast<double>(c.sim_held) / static_cast<double>(c.sim_runs);
      }
    }
  }
  return out;
}

std::vector<std::vector<double>> success_values(const ComparisonResult& result,
                                                const std::string& outcome) {
  const std::size_t P = result.spec.problems.size(), V = result.spec.variants.size();
  std::vector<std::vector<double>> out(P, std::vector<double>(V, kNaN));
  for (std::size_t p = 0; p < P; ++p) {
    for (std::size_t v = 0; v < V; ++v) {
      const CellResult& c = result.cell(p, v);
      if (!c.done) continue;
      std::optional<bool> value;
      if (outcome == "planned") value = c.planned;
      if (outcome == "feasible") value = c.feasible;
      if (outcome == "reachable") value = c.reachable;
      if (value) out[p][v] = *value ? 1.0 : 0.0;
    }
  }
  return out;
}

std::vector<std::vector<double>> stage_times(const ComparisonResult& result,
                                             const std::string& stage) {
  const std::size_t P = result.spec.problems.size(), V = result.spec.variants.size();
  std::vector<std::vector<double>> out(P, std::vector<double>(V, kNaN));
  for (std::size_t p = 0; p < P; ++p) {
    for (std::size_t v = 0; v < V; ++v) {
      for (const auto& [name, s] : result.cell(p, v).time_s) {
        if (name == stage) out[p][v] = s;
      }
    }
  }
  return out;
}

std::string measure_primary(const ComparisonResult& result, std::size_t measure) {
  // The primary a plugin reports is known from any cell that evaluated it.
  for (const CellResult& c : result.cells) {
    if (measure < c.measures.size() && !c.measures[measure].primary.empty()) {
      return c.measures[measure].primary;
    }
  }
  return "";
}

std::optional<std::size_t> measure_with_primary(const ComparisonResult& result,
                                                const std::string& primary) {
  for (std::size_t m = 0; m < result.spec.measures.size(); ++m) {
    if (measure_primary(result, m) == primary) return m;
  }
  return std::nullopt;
}

}  // namespace graspkit
