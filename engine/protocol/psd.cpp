#include "engine/protocol/psd.hpp"

#include <algorithm>
#include <cmath>
#include <string>

#include "engine/core/errors.hpp"

namespace triaxcal::engine {

void validate_psd(const std::vector<PsdPoint>& psd) {
  if (psd.size() < 2) throw InputError("specimen.psd needs at least two rows [diameter_mm, fraction_passing]");
  for (std::size_t k = 0; k < psd.size(); ++k) {
    const auto& p = psd[k];
    const std::string row = "specimen.psd row " + std::to_string(k + 1);
    if (!(p.diameter > 0.0) || !std::isfinite(p.diameter)) throw InputError(row + ": diameter must be positive");
    if (!(p.fraction_passing >= 0.0 && p.fraction_passing <= 1.0))
      throw InputError(row + ": fraction_passing must be within [0, 1]");
    if (k > 0 && !(p.diameter > psd[k - 1].diameter))
      throw InputError(row + ": diameters must be strictly ascending");
    if (k > 0 && p.fraction_passing < psd[k - 1].fraction_passing)
      throw InputError(row + ": fraction_passing must not decrease");
  }
  if (psd.back().fraction_passing != 1.0) throw InputError("specimen.psd must end at fraction_passing 1.0");
  if (!(psd.front().fraction_passing < 1.0)) throw InputError("specimen.psd must start below fraction_passing 1.0");
}

double diameter_at_fraction(const std::vector<PsdPoint>& psd, double fraction) {
  if (fraction <= psd.front().fraction_passing) return psd.front().diameter;
  for (std::size_t k = 1; k < psd.size(); ++k) {
    const auto &a = psd[k - 1], &b = psd[k];
    if (fraction <= b.fraction_passing && b.fraction_passing > a.fraction_passing) {
      const double t = (fraction - a.fraction_passing) / (b.fraction_passing - a.fraction_passing);
      return a.diameter + t * (b.diameter - a.diameter);
    }
  }
  return psd.back().diameter;
}

std::vector<double> sample_diameters(const std::vector<PsdPoint>& psd, std::size_t count,
                                     std::mt19937_64& rng) {
  validate_psd(psd);
  // Number weight of each interval: (mass share / width) * integral of d^-3.
  std::vector<double> weight(psd.size() - 1, 0.0);
  for (std::size_t k = 1; k < psd.size(); ++k) {
    const double a = psd[k - 1].diameter, b = psd[k].diameter;
    const double mass = psd[k].fraction_passing - psd[k - 1].fraction_passing;
    weight[k - 1] = mass / (b - a) * 0.5 * (1.0 / (a * a) - 1.0 / (b * b));
  }
  std::discrete_distribution<std::size_t> pick(weight.begin(), weight.end());
  std::uniform_real_distribution<double> u(0.0, 1.0);
  std::vector<double> out(count);
  for (auto& d : out) {
    const std::size_t k = pick(rng) + 1;
    const double ia = 1.0 / (psd[k - 1].diameter * psd[k - 1].diameter);
    const double ib = 1.0 / (psd[k].diameter * psd[k].diameter);
    d = 1.0 / std::sqrt(ia - u(rng) * (ia - ib));
  }
  return out;
}

double mass_median_diameter(std::vector<double> d) {
  if (d.empty()) return 0.0;
  std::sort(d.begin(), d.end());
  double total = 0.0;
  for (double v : d) total += v * v * v;
  double acc = 0.0;
  for (double v : d) {
    acc += v * v * v;
    if (acc >= 0.5 * total) return v;
  }
  return d.back();
}

}  // namespace triaxcal::engine
