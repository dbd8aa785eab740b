#include "engine/stats/nonparametric.h"

#include <algorithm>
#include <cmath>
#include <map>
#include <numeric>

namespace dyret {

namespace {

double normalCdf(double z) {
  return 0.5 * std::erfc(-z / std::sqrt(2.0));
}

/// Number of ways (of C(n1 + n2, n1)) to get each U, by the usual recurrence.
std::vector<double> exactUDistribution(int n1, int n2) {
  // f(n1, n2, u) = f(n1 - 1, n2, u - n2) + f(n1, n2 - 1, u)
  std::vector<std::vector<std::vector<double>>> f(n1 + 1, std::vector<std::vector<double>>(n2 + 1));
  for (int i = 0; i <= n1; ++i) {
    for (int j = 0; j <= n2; ++j) {
      f[i][j].assign(i * j + 1, 0.0);
      if (i == 0 || j == 0) {
        f[i][j][0] = 1.0;
        continue;
      }
      for (int u = 0; u <= i * j; ++u) {
        double count = 0.0;
        if (u - j >= 0 && u - j <= (i - 1) * j) {
          count += f[i - 1][j][u - j];
        }
        if (u <= i * (j - 1)) {
          count += f[i][j - 1][u];
        }
        f[i][j][u] = count;
      }
    }
  }
  return f[n1][n2];
}

}  // namespace

MannWhitneyResult mannWhitneyU(const std::vector<double>& a, const std::vector<double>& b) {
  MannWhitneyResult r;
  const int n1 = static_cast<int>(a.size());
  const int n2 = static_cast<int>(b.size());
  if (n1 == 0 || n2 == 0) {
    return r;
  }
  // Midranks of the pooled sample.
  std::vector<std::pair<double, int>> pooled;
  for (double v : a)
    pooled.emplace_back(v, 0);
  for (double v : b)
    pooled.emplace_back(v, 1);
  std::sort(pooled.begin(), pooled.end());
  const int n = n1 + n2;
  double rank_sum_a = 0.0;
  double tie_term = 0.0;
  bool ties = false;
  for (int i = 0; i < n;) {
    int j = i;
    while (j < n && pooled[j].first == pooled[i].first) {
      ++j;
    }
    const double midrank = 0.5 * (i + 1 + j);
    const int t = j - i;
    if (t > 1) {
      ties = true;
      tie_term += double(t) * t * t - t;
    }
    for (int k = i; k < j; ++k) {
      if (pooled[k].second == 0) {
        rank_sum_a += midrank;
      }
    }
    i = j;
  }
  r.u1 = rank_sum_a - n1 * (n1 + 1) / 2.0;
  const double u2 = double(n1) * n2 - r.u1;
  r.u = std::min(r.u1, u2);
  if (!ties && n1 * n2 <= 400) {
    const auto counts = exactUDistribution(n1, n2);
    const double total = std::accumulate(counts.begin(), counts.end(), 0.0);
    double tail = 0.0;
    for (int u = 0; u <= static_cast<int>(std::floor(r.u + 1e-9)); ++u) {
      tail += counts[u];
    }
    r.p_value = std::min(1.0, 2.0 * tail / total);
    r.exact = true;
    return r;
  }
  const double mean = n1 * n2 / 2.0;
  const double variance = n1 * n2 / 12.0 * ((n + 1) - tie_term / (double(n) * (n - 1)));
  if (variance <= 0.0) {
    r.p_value = 1.0;
    return r;
  }
  const double z = std::max(0.0, std::abs(r.u1 - mean) - 0.5) / std::sqrt(variance);
  r.p_value = std::min(1.0, 2.0 * (1.0 - normalCdf(z)));
  return r;
}

std::vector<double> holmAdjust(const std::vector<double>& p) {
  const std::size_t m = p.size();
  std::vector<std::size_t> order(m);
  std::iota(order.begin(), order.end(), 0);
  std::stable_sort(order.begin(), order.end(),
                   [&](std::size_t x, std::size_t y) { return p[x] < p[y]; });
  std::vector<double> adjusted(m);
  double running = 0.0;
  for (std::size_t i = 0; i < m; ++i) {
    running = std::max(running, std::min(1.0, (m - i) * p[order[i]]));
    adjusted[order[i]] = running;
  }
  return adjusted;
}

double cliffsDelta(const std::vector<double>& a, const std::vector<double>& b) {
  if (a.empty() || b.empty()) {
    return 0.0;
  }
  long long greater = 0;
  long long less = 0;
  for (double x : a) {
    for (double y : b) {
      greater += x > y;
      less += x < y;
    }
  }
  return double(greater - less) / (double(a.size()) * double(b.size()));
}

SampleSummary summarize(std::vector<double> values) {
  SampleSummary s;
  s.n = static_cast<int>(values.size());
  if (values.empty()) {
    return s;
  }
  std::sort(values.begin(), values.end());
  s.min = values.front();
  s.max = values.back();
  s.median = s.n % 2 ? values[s.n / 2] : 0.5 * (values[s.n / 2 - 1] + values[s.n / 2]);
  s.mean = std::accumulate(values.begin(), values.end(), 0.0) / s.n;
  if (s.n > 1) {
    double sum_sq = 0.0;
    for (double v : values) {
      sum_sq += (v - s.mean) * (v - s.mean);
    }
    s.sd = std::sqrt(sum_sq / (s.n - 1));
  }
  return s;
}

}  // namespace dyret
