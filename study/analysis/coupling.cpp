#include "study/analysis/coupling.hpp"

#include <algorithm>
#include <cmath>
#include <limits>

#include <fmt/format.h>

#include "study/analysis/quadratic_form.hpp"
#include "study/analysis/sobol.hpp"

namespace triaxcal::study::analysis {

namespace {
constexpr double kNaN = std::numeric_limits<double>::quiet_NaN();
}

std::string to_string(CouplingVerdict v) {
  switch (v) {
    case CouplingVerdict::coupled: return "coupled";
    case CouplingVerdict::not_coupled: return "not coupled";
    case CouplingVerdict::not_enough_data: return "not enough data";
  }
  return "?";
}

std::vector<CoupledEffect> coupled_effects(const ResponseSurface& s, const CouplingOptions& options) {
  const std::vector<std::string> names = s.factor_names();
  const QuadraticForm q = quadratic_form(s);
  const double width = s.coefficients.empty() || s.k() > 10 ? kNaN : range_over_cube(q).width();
  const SobolIndices exact = s.coefficients.empty() ? SobolIndices{} : sobol_indices_exact(s);

  std::vector<CoupledEffect> out;
  for (int i = 0; i < s.k(); ++i) {
    for (int j = i + 1; j < s.k(); ++j) {
      CoupledEffect e;
      e.i = i;
      e.j = j;
      e.factor_i = names[i];
      e.factor_j = names[j];
      const Coefficient* bi = s.find({TermKind::linear, i, -1});
      const Coefficient* bj = s.find({TermKind::linear, j, -1});
      e.main_i = bi ? bi->estimate : 0.0;
      e.main_j = bj ? bj->estimate : 0.0;

      const Term pair{TermKind::interaction, i, j};
      const Coefficient* bij = s.find(pair);
      if (!bij) {
        e.interaction = e.std_error = e.ci_low = e.ci_high = e.p_value = kNaN;
        e.relative_to_main = e.range_share = e.variance_share = kNaN;
        e.verdict = CouplingVerdict::not_enough_data;
        e.reason = "interaction not in the fitted model";
        for (const auto& d : s.dropped)
          if (d.term == pair) e.reason = "interaction not fitted: " + d.reason;
        out.push_back(e);
        continue;
      }
      e.interaction = bij->estimate;
      e.std_error = bij->std_error;
      e.ci_low = bij->ci_low;
      e.ci_high = bij->ci_high;
      e.p_value = bij->p_value;
      const double main = std::max(std::abs(e.main_i), std::abs(e.main_j));
      e.relative_to_main = main > 0.0 ? std::abs(e.interaction) / main : kNaN;
      e.range_share = width > 0.0 ? 2.0 * std::abs(e.interaction) / width : kNaN;
      e.variance_share = exact.second_order.size() ? exact.second_order(i, j) : kNaN;

      if (s.no_error_dof || std::isnan(e.p_value)) {
        e.verdict = CouplingVerdict::not_enough_data;
        e.reason = s.no_error_dof ? "no error degrees of freedom to test the interaction against"
                                  : "the interaction's p-value is undefined (zero scatter)";
      } else if (e.p_value < options.alpha) {
        e.verdict = CouplingVerdict::coupled;
        e.reason = fmt::format("p = {:.3g} < {:g}", e.p_value, options.alpha);
      } else {
        e.verdict = CouplingVerdict::not_coupled;
        e.reason = fmt::format("p = {:.3g} >= {:g}", e.p_value, options.alpha);
      }
      out.push_back(e);
    }
  }
  return out;
}

}  // namespace triaxcal::study::analysis
