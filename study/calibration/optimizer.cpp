#include "study/calibration/optimizer.hpp"

#include <algorithm>
#include <cmath>
#include <limits>
#include <nlopt.hpp>

namespace triaxcal::study::calibration {
namespace {

struct Context {
  const CodedFunction* f;
  std::vector<double> best_x;
  double best = std::numeric_limits<double>::infinity();
};

double trampoline(const std::vector<double>& x, std::vector<double>& /*grad: derivative-free*/, void* data) {
  auto* c = static_cast<Context*>(data);
  double v = (*c->f)(x);
  // NaN (a failed run, a surrogate that cannot predict) is a bad point,
  // not a reason for NLopt to stop.
  if (!std::isfinite(v)) v = 1e30;
  if (v < c->best) c->best = v, c->best_x = x;
  return v;
}

Minimum run(nlopt::algorithm algorithm, const CodedFunction& f, std::vector<double> x, int max_eval, double step,
            double rel_tol, const std::vector<double>& lower, const std::vector<double>& upper) {
  const auto n = static_cast<unsigned>(x.size());
  nlopt::opt opt(algorithm, n);
  opt.set_lower_bounds(lower);
  opt.set_upper_bounds(upper);
  Context c{&f, x, std::numeric_limits<double>::infinity()};
  opt.set_min_objective(trampoline, &c);
  opt.set_maxeval(max_eval);
  if (rel_tol > 0.0) opt.set_xtol_rel(rel_tol);
  for (std::size_t i = 0; i < x.size(); ++i) x[i] = std::clamp(x[i], lower[i], upper[i]);
  if (step > 0.0) {
    // The initial step must fit the box, or BOBYQA refuses to start.
    double room = step;
    for (std::size_t i = 0; i < x.size(); ++i) room = std::min(room, 0.5 * (upper[i] - lower[i]));
    opt.set_initial_step(room);
  }
  Minimum m;
  m.algorithm = opt.get_algorithm_name();
  double value = 0.0;
  try {
    opt.optimize(x, value);
  } catch (const std::exception& e) {
    m.note = std::string(opt.get_algorithm_name()) + ": " + e.what() + " (the best point reached is used)";
  }
  m.x = c.best_x.empty() ? x : c.best_x;
  m.value = c.best;
  return m;
}

}  // namespace

Minimum minimise_multistart(const CodedFunction& f, const std::vector<double>& lower, const std::vector<double>& upper,
                            const std::vector<std::vector<double>>& starts, int max_global, int max_local) {
  std::vector<double> centre(lower.size());
  for (std::size_t i = 0; i < centre.size(); ++i) centre[i] = 0.5 * (lower[i] + upper[i]);
  // max_global = 0: local searches only (NLopt reads maxeval 0 as no limit).
  Minimum best;
  std::vector<std::vector<double>> from;
  if (max_global > 0) {
    best = run(nlopt::GN_DIRECT_L, f, centre, max_global, 0.0, 1e-4, lower, upper);
    from.push_back(best.x);
  } else {
    best.x = centre;
    best.value = f(centre);
    if (!std::isfinite(best.value)) best.value = 1e30;
  }
  from.insert(from.end(), starts.begin(), starts.end());
  std::string notes = best.note;
  for (const auto& s : from) {
    Minimum m = run(nlopt::LN_BOBYQA, f, s, max_local, 0.2, 1e-6, lower, upper);
    if (!m.note.empty()) notes += (notes.empty() ? "" : "; ") + m.note;
    if (m.value < best.value) best = m;
  }
  best.algorithm = (max_global > 0 ? "DIRECT-L then BOBYQA from " : "BOBYQA from ") + std::to_string(from.size()) + " starts";
  best.note = notes;
  return best;
}

Minimum minimise_local(const CodedFunction& f, const std::vector<double>& start, int max_evaluations,
                       double initial_step, double relative_tolerance) {
  const std::vector<double> lower(start.size(), -1.0), upper(start.size(), 1.0);
  return run(nlopt::LN_BOBYQA, f, start, max_evaluations, initial_step, relative_tolerance, lower, upper);
}

}  // namespace triaxcal::study::calibration
