#pragma once
// Synthetic designs for the analysis tests: full grids in coded and natural
// units, replicated, with Gaussian noise from a seeded generator (no DEM).
#include <cmath>
#include <cstdint>
#include <functional>
#include <numbers>
#include <random>
#include <vector>

#include "study/analysis/coded.hpp"
#include "study/analysis/response_surface.hpp"

namespace triaxcal::study::analysis::testing {

// Standard normal by Box-Muller from the generator's top 53 bits, so that a
// test's numbers do not depend on the standard library's distributions.
class Normal {
 public:
  explicit Normal(std::uint64_t seed) : g_(seed) {}
  double operator()() {
    const double u1 = (static_cast<double>(g_() >> 11) + 0.5) * 0x1.0p-53;
    const double u2 = static_cast<double>(g_() >> 11) * 0x1.0p-53;
    return std::sqrt(-2.0 * std::log(u1)) * std::cos(2.0 * std::numbers::pi * u2);
  }

 private:
  std::mt19937_64 g_;
};

// Every combination of the coded levels for k factors (first factor slowest).
inline Eigen::MatrixXd coded_grid(int k, const std::vector<double>& levels) {
  long n = 1;
  for (int i = 0; i < k; ++i) n *= static_cast<long>(levels.size());
  Eigen::MatrixXd c(n, k);
  for (long r = 0; r < n; ++r) {
    long code = r;
    for (int i = k - 1; i >= 0; --i) {
      c(r, i) = levels[code % levels.size()];
      code /= static_cast<long>(levels.size());
    }
  }
  return c;
}

// Samples at the coded points `c` (each repeated `replicates` times, one
// group per point) in natural units of `ranges`, with y = f(c) + sigma * N(0, 1).
inline Samples make_samples(const Eigen::MatrixXd& c, int replicates,
                            const std::vector<FactorRange>& ranges,
                            const std::function<double(const Eigen::VectorXd&)>& f, double sigma,
                            Normal& noise) {
  Samples s;
  for (const auto& r : ranges) s.factor_names.push_back(r.name);
  const Eigen::MatrixXd x = from_coded(c, ranges);
  const long n = c.rows() * replicates;
  s.x.resize(n, c.cols());
  s.y.resize(n);
  long row = 0;
  for (Eigen::Index p = 0; p < c.rows(); ++p)
    for (int rep = 0; rep < replicates; ++rep, ++row) {
      s.x.row(row) = x.row(p);
      s.y[row] = f(c.row(p).transpose()) + sigma * noise();
      s.group.push_back(p);
    }
  return s;
}

// Three DEM-like factors with ranges in natural units.
inline std::vector<FactorRange> three_factors() {
  return {{"material.sliding_friction", 0.2, 0.6},
          {"material.rolling_friction", 0.0, 0.4},
          {"material.youngs_modulus", 5e7, 5e8}};
}

}  // namespace triaxcal::study::analysis::testing
