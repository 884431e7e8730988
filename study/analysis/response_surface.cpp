#include "study/analysis/response_surface.hpp"

#include <algorithm>
#include <cmath>
#include <limits>
#include <map>
#include <stdexcept>


#include "study/analysis/distributions.hpp"
#include "study/analysis/least_squares.hpp"

namespace triaxcal::study::analysis {

namespace {

constexpr double kNaN = std::numeric_limits<double>::quiet_NaN();

// Replicate groups as indices 0..m-1 per sample: samples that share a given
// id or whose coded rows coincide are replicates of one design point (union
// of both relations, so ids never split a point that was run twice).
std::vector<int> group_indices(const std::vector<std::int64_t>& ids, const Eigen::MatrixXd& c) {
  const auto n = static_cast<std::size_t>(c.rows());
  std::vector<std::size_t> parent(n);
  for (std::size_t i = 0; i < n; ++i) parent[i] = i;
  auto root = [&](std::size_t i) {
    while (parent[i] != i) i = parent[i] = parent[parent[i]];
    return i;
  };
  auto join = [&](std::size_t a, std::size_t b) { parent[root(a)] = root(b); };
  std::map<std::int64_t, std::size_t> first_of_id;
  for (std::size_t i = 0; i < ids.size(); ++i) {
    auto [it, inserted] = first_of_id.emplace(ids[i], i);
    if (!inserted) join(i, it->second);
  }
  std::vector<std::size_t> points;  // first sample of each distinct coded row
  for (std::size_t i = 0; i < n; ++i) {
    bool found = false;
    for (std::size_t p : points)
      if (c.cols() == 0 || (c.row(i) - c.row(p)).cwiseAbs().maxCoeff() <= 1e-9) {
        join(i, p);
        found = true;
        break;
      }
    if (!found) points.push_back(i);
  }
  std::map<std::size_t, int> index;
  std::vector<int> g(n);
  for (std::size_t i = 0; i < n; ++i)
    g[i] = index.emplace(root(i), static_cast<int>(index.size())).first->second;
  return g;
}

bool group_mixes_points(const std::vector<int>& g, const Eigen::MatrixXd& c) {
  std::map<int, Eigen::Index> first;
  for (Eigen::Index i = 0; i < c.rows(); ++i) {
    auto [it, inserted] = first.emplace(g[i], i);
    if (!inserted && c.cols() > 0 && (c.row(i) - c.row(it->second)).cwiseAbs().maxCoeff() > 1e-9)
      return true;
  }
  return false;
}

ModelOrder lower(ModelOrder o) {
  return o == ModelOrder::quadratic ? ModelOrder::linear_interactions : ModelOrder::linear;
}

void set_statistics_nan(ResponseSurface& s) {
  s.r2 = s.r2_adj = s.press = s.q2 = s.residual_se = kNaN;
  s.error_variance = s.pure_error_sd = s.lack_of_fit_f = s.lack_of_fit_p = kNaN;
  s.ss_lack_of_fit = kNaN;
  s.no_error_dof = true;
}

}  // namespace

std::vector<std::string> ResponseSurface::factor_names() const {
  std::vector<std::string> names;
  for (const auto& r : ranges) names.push_back(r.name);
  return names;
}

const Coefficient* ResponseSurface::find(const Term& t) const {
  for (const auto& c : coefficients)
    if (c.term == t) return &c;
  return nullptr;
}

double ResponseSurface::predict_coded(const Eigen::VectorXd& c) const {
  if (coefficients.empty()) return kNaN;
  double y = 0.0;
  for (const auto& b : coefficients) y += b.estimate * b.term.value(c);
  return y;
}

double ResponseSurface::predict(const Eigen::VectorXd& x) const {
  return predict_coded(to_coded_point(x, ranges));
}

ResponseSurface fit_response_surface(const Samples& samples, const FitOptions& options) {
  const Eigen::Index k = samples.x.cols();
  if (samples.y.size() != samples.x.rows())
    throw std::invalid_argument("fit_response_surface: x has " + std::to_string(samples.x.rows()) +
                                " rows but y has " + std::to_string(samples.y.size()) + " values");
  if (!samples.factor_names.empty() && samples.factor_names.size() != static_cast<std::size_t>(k))
    throw std::invalid_argument("fit_response_surface: factor name count and x columns differ");
  if (!samples.group.empty() && samples.group.size() != static_cast<std::size_t>(samples.y.size()))
    throw std::invalid_argument("fit_response_surface: group ids and samples differ in number");
  if (!options.ranges.empty() && options.ranges.size() != static_cast<std::size_t>(k))
    throw std::invalid_argument("fit_response_surface: range count and x columns differ");

  ResponseSurface s;
  s.requested_order = options.order;
  s.error_basis = options.error;

  // Samples with a non-finite value (a failed run) are left out.
  std::vector<Eigen::Index> used;
  for (Eigen::Index i = 0; i < samples.x.rows(); ++i)
    if (std::isfinite(samples.y[i]) && samples.x.row(i).allFinite()) used.push_back(i);
  const auto n = static_cast<Eigen::Index>(used.size());
  s.n_samples = static_cast<int>(n);
  s.n_discarded = static_cast<int>(samples.x.rows() - n);
  if (s.n_discarded > 0)
    s.notes.push_back(std::to_string(s.n_discarded) + " sample(s) with a non-finite value left out");
  Eigen::MatrixXd x(n, k);
  Eigen::VectorXd y(n);
  std::vector<std::int64_t> ids;
  for (Eigen::Index r = 0; r < n; ++r) {
    x.row(r) = samples.x.row(used[r]);
    y[r] = samples.y[used[r]];
    if (!samples.group.empty()) ids.push_back(samples.group[used[r]]);
  }

  s.ranges = options.ranges.empty() ? ranges_from_samples(x, samples.factor_names) : options.ranges;
  const std::vector<std::string> names = s.factor_names();
  const Eigen::MatrixXd c = to_coded(x, s.ranges);

  const std::vector<int> g = group_indices(ids, c);
  s.n_groups = g.empty() ? 0 : *std::max_element(g.begin(), g.end()) + 1;
  if (group_mixes_points(g, c))
    s.notes.push_back("a replicate group holds different design points: its scatter is not pure error");

  // Terms: what the design can estimate of the requested order, then, if
  // that leaves no residual dof, the first lower order that does.
  const TermSelection requested =
      select_estimable_terms(c, model_terms(static_cast<int>(k), options.order), names,
                             options.alias_tolerance);
  TermSelection chosen = requested;
  s.order = options.order;
  if (options.keep_residual_dof) {
    for (ModelOrder o = options.order;
         n - static_cast<Eigen::Index>(chosen.kept.size()) <= 0 && o != ModelOrder::linear;) {
      o = lower(o);
      TermSelection t = select_estimable_terms(c, model_terms(static_cast<int>(k), o), names,
                                               options.alias_tolerance);
      if (n - static_cast<Eigen::Index>(t.kept.size()) > 0) {
        chosen = std::move(t);
        // With one factor there are no interactions: name the model linear.
        if (model_terms(static_cast<int>(k), o) == model_terms(static_cast<int>(k), ModelOrder::linear))
          o = ModelOrder::linear;
        s.order = o;
        s.notes.push_back("model reduced from " + to_string(options.order) + " to " + to_string(o) +
                          " to leave residual degrees of freedom");
      }
    }
  }
  s.dropped = requested.dropped;
  for (const Term& t : requested.kept)
    if (std::find(chosen.kept.begin(), chosen.kept.end(), t) == chosen.kept.end())
      s.dropped.push_back({t, "left out to keep residual degrees of freedom (model reduced to " +
                                  to_string(s.order) + ")"});
  s.rank_deficient = !requested.dropped.empty();
  if (s.rank_deficient)
    s.notes.push_back(std::to_string(requested.dropped.size()) +
                      " term(s) of the requested model not estimable from this design");

  const auto p = static_cast<Eigen::Index>(chosen.kept.size());
  s.n_parameters = static_cast<int>(p);
  s.dof_residual = static_cast<int>(n - p);
  if (p == 0) {
    s.notes.push_back("no samples: nothing fitted");
    s.sse = s.sst = kNaN;
    set_statistics_nan(s);
    return s;
  }

  // Ordinary least squares (least_squares.hpp); X has full column rank by
  // construction, so the covariance and the leverages exist.
  const Eigen::MatrixXd X = model_matrix(chosen.kept, c);
  const LeastSquares fit(X);
  const Eigen::VectorXd b = fit.solve(y);
  const Eigen::MatrixXd unscaled = fit.unscaled_covariance();

  s.residuals = y - X * b;
  s.leverage = fit.leverage();
  s.sse = s.residuals.squaredNorm();
  s.sst = (y.array() - y.mean()).matrix().squaredNorm();

  const bool sst_ok = s.sst > 0.0;
  s.r2 = sst_ok ? 1.0 - s.sse / s.sst : kNaN;
  s.r2_adj = sst_ok && s.dof_residual > 0 && n > 1
                 ? 1.0 - (s.sse / s.dof_residual) / (s.sst / static_cast<double>(n - 1))
                 : kNaN;
  s.residual_se = s.dof_residual > 0 ? std::sqrt(s.sse / s.dof_residual) : kNaN;
  if (!sst_ok) s.notes.push_back("the response does not vary: R^2 and Q^2 undefined");

  // PRESS from the hat diagonal: e_(i) = e_i / (1 - h_ii) is the residual of
  // sample i in the fit without it.
  if (s.leverage.maxCoeff() < 1.0 - 1e-10) {
    s.press = (s.residuals.array() / (1.0 - s.leverage.array())).square().sum();
    s.q2 = sst_ok ? 1.0 - s.press / s.sst : kNaN;
  } else {
    s.press = s.q2 = kNaN;
    s.notes.push_back("a sample has leverage 1 (fitted exactly): leave-one-out Q^2 undefined");
  }

  // Pure error and lack of fit.
  std::vector<double> sum(s.n_groups, 0.0);
  std::vector<int> count(s.n_groups, 0);
  for (Eigen::Index i = 0; i < n; ++i) {
    sum[g[i]] += y[i];
    ++count[g[i]];
  }
  s.ss_pure_error = 0.0;
  for (Eigen::Index i = 0; i < n; ++i) s.ss_pure_error += std::pow(y[i] - sum[g[i]] / count[g[i]], 2);
  s.dof_pure_error = static_cast<int>(n) - s.n_groups;
  s.has_replicates = s.dof_pure_error > 0;
  s.pure_error_sd = s.has_replicates ? std::sqrt(s.ss_pure_error / s.dof_pure_error) : kNaN;
  s.dof_lack_of_fit = s.n_groups - static_cast<int>(p);
  s.ss_lack_of_fit = std::max(s.sse - s.ss_pure_error, 0.0);
  s.lack_of_fit_f = s.lack_of_fit_p = kNaN;
  if (!s.has_replicates) {
    s.notes.push_back("no replicates: no pure error, no lack-of-fit test");
  } else if (s.dof_lack_of_fit <= 0) {
    s.notes.push_back("as many parameters as design points: no lack-of-fit test");
  } else if (s.ss_pure_error > 0.0) {
    s.lack_of_fit_f =
        (s.ss_lack_of_fit / s.dof_lack_of_fit) / (s.ss_pure_error / s.dof_pure_error);
    s.lack_of_fit_p = f_upper_p(s.lack_of_fit_f, s.dof_lack_of_fit, s.dof_pure_error);
  } else if (s.ss_lack_of_fit > 1e-12 * std::max(s.sst, 1e-300)) {
    // Replicates agree exactly (a deterministic model): any misfit is lack of fit.
    s.lack_of_fit_f = std::numeric_limits<double>::infinity();
    s.lack_of_fit_p = 0.0;
  }

  // The variance behind the coefficient statistics.
  if (options.error == ErrorBasis::pure_error) {
    s.dof_error = s.dof_pure_error;
    s.error_variance = s.has_replicates ? s.ss_pure_error / s.dof_pure_error : kNaN;
  } else {
    s.dof_error = s.dof_residual;
    s.error_variance = s.dof_residual > 0 ? s.sse / s.dof_residual : kNaN;
  }
  s.no_error_dof = s.dof_error <= 0;
  if (s.no_error_dof) {
    s.dof_error = 0;
    s.notes.push_back(options.error == ErrorBasis::pure_error
                          ? "no replicates: no pure-error variance, coefficient tests undefined"
                          : "no residual degrees of freedom: coefficient tests undefined");
  }
  s.covariance = s.error_variance * unscaled;
  const double tcrit = t_critical(options.confidence, s.dof_error);
  for (Eigen::Index j = 0; j < p; ++j) {
    Coefficient co;
    co.term = chosen.kept[j];
    co.label = label(co.term, names);
    co.estimate = b[j];
    co.std_error = std::sqrt(s.covariance(j, j));
    co.t = co.estimate / co.std_error;
    co.p_value = t_two_sided_p(co.t, s.dof_error);
    co.ci_low = co.estimate - tcrit * co.std_error;
    co.ci_high = co.estimate + tcrit * co.std_error;
    s.coefficients.push_back(co);
  }
  return s;
}

}  // namespace triaxcal::study::analysis
