#include "study/calibration/surrogate.hpp"

#include <algorithm>
#include <cmath>
#include <fmt/core.h>
#include <limits>

#include "study/analysis/least_squares.hpp"

namespace triaxcal::study::calibration {
namespace {
constexpr double kNaN = std::numeric_limits<double>::quiet_NaN();
}  // namespace

std::vector<double> features_of(const TestRun& run, const std::vector<double>& grid, const CalibrationSpec& spec) {
  std::vector<double> f;
  f.reserve(2 * grid.size() + spec.responses.size());
  const double s3 = run.curve.confining_pressure_kPa > 0.0 ? run.curve.confining_pressure_kPa : 1.0;
  for (double e : grid) f.push_back(interpolate(run.curve.axial_strain, run.curve.deviator_stress_kPa, e) / s3);
  for (double e : grid) f.push_back(interpolate(run.curve.axial_strain, run.curve.volumetric_strain, e));
  for (const auto& r : spec.responses) {
    const auto it = run.responses.find(r);
    f.push_back(it == run.responses.end() ? kNaN : it->second);
  }
  return f;
}

CurveSurrogate::CurveSurrogate(const CalibrationSpec& spec, std::vector<int> targets,
                               std::vector<std::vector<double>> grids)
    : spec_(spec), targets_(std::move(targets)), grids_(std::move(grids)) {}

bool CurveSurrogate::fit(const std::vector<Evaluation>& evaluations, const std::vector<double>& centre, double radius) {
  const int k = static_cast<int>(spec_.free.size());
  // The evaluations with every fitted target done, averaged over seeds.
  std::vector<std::vector<double>> xs;
  std::vector<std::vector<std::vector<double>>> ys;  // [point][target] features
  std::vector<bool> low;                              // [point] on the small specimens
  double particles_low = 0.0, particles_high = 0.0;   // summed over the runs that know them
  int runs_low = 0, runs_high = 0;
  for (const auto& e : evaluations) {
    std::vector<std::vector<double>> per_target;
    bool ok = true;
    for (std::size_t ti = 0; ti < targets_.size() && ok; ++ti) {
      std::vector<double> sum;
      int n = 0;
      for (const auto& r : e.runs) {
        if (r.target != targets_[ti]) continue;
        if (!r.ok) {
          ok = false;
          break;
        }
        const auto f = features_of(r, grids_[ti], spec_);
        if (sum.empty()) sum.assign(f.size(), 0.0);
        for (std::size_t j = 0; j < f.size(); ++j) sum[j] += f[j];
        ++n;
      }
      if (n == 0) ok = false;
      if (!ok) break;
      for (double& v : sum) v /= n;
      per_target.push_back(std::move(sum));
    }
    if (!ok) continue;
    xs.push_back(to_coded(spec_.free, e.values));
    ys.push_back(std::move(per_target));
    low.push_back(e.fidelity == Fidelity::low);
    for (const auto& r : e.runs)
      if (r.particles > 0) {
        (low.back() ? particles_low : particles_high) += static_cast<double>(r.particles);
        ++(low.back() ? runs_low : runs_high);
      }
  }
  points_ = static_cast<int>(xs.size());
  low_points_ = static_cast<int>(std::count(low.begin(), low.end(), true));
  if (points_ < k + 2) return false;

  // Multi-fidelity: the features of a small-specimen point are the large
  // specimens' plus a difference, modelled by a fidelity indicator (a
  // constant shift of every feature) and, once the large specimens have
  // enough points to fix them, its products with the linear terms (a shift
  // that varies across the box). The prediction is the large specimens'
  // (indicator 0). Without a large-specimen point the difference cannot be
  // told from the surface itself, and the small specimens' surface stands
  // for both.
  const int high_points = points_ - low_points_;
  fidelity_terms_ = low_points_ == 0 || high_points == 0         ? 0
                    : high_points >= k + 3 && low_points_ >= k + 1 ? 1 + k
                                                                  : 1;

  // As many terms as the points support with a few degrees of freedom to
  // spare for the noise: full quadratic, then squares without
  // interactions, then linear.
  using analysis::ModelOrder;
  const int full = static_cast<int>(analysis::model_terms(k, ModelOrder::quadratic).size());
  const int for_surface = points_ - fidelity_terms_;
  order_ = for_surface >= full + 3          ? ModelOrder::quadratic
           : for_surface >= 1 + 2 * k + 2 ? ModelOrder::linear_squares
                                          : ModelOrder::linear;
  terms_ = analysis::model_terms(k, order_);

  // A small specimen's curves scatter more from packing to packing: a
  // packing average over N grains has a variance ~ 1/N, so its points weigh
  // N_small / N_large (1 where the runs do not say their particle count).
  const double low_weight = runs_low > 0 && runs_high > 0 && particles_high > 0.0
                                ? std::min(1.0, (particles_low / runs_low) / (particles_high / runs_high))
                                : 1.0;

  const Eigen::Index n = points_, p_surface = static_cast<Eigen::Index>(terms_.size());
  const Eigen::Index p = p_surface + fidelity_terms_;
  Eigen::MatrixXd coded(n, k);
  analysis::LeastSquaresOptions options;
  options.weights = Eigen::VectorXd::Ones(n);
  for (Eigen::Index i = 0; i < n; ++i) {
    const auto& x = xs[static_cast<std::size_t>(i)];
    coded.row(i) = Eigen::Map<const Eigen::RowVectorXd>(x.data(), k);
    if (!centre.empty()) {
      double d2 = 0.0;
      for (std::size_t j = 0; j < x.size(); ++j) d2 += (x[j] - centre[j]) * (x[j] - centre[j]);
      const double r = std::max(radius, 0.25);
      options.weights(i) = 1.0 / (1.0 + d2 / (r * r));
    }
    if (low[static_cast<std::size_t>(i)]) options.weights(i) *= low_weight;
  }
  // A small ridge on the non-constant terms keeps nearly collinear points
  // (a local search clustering its verifications) from blowing up the fit.
  options.ridge = Eigen::VectorXd::Constant(p, 1e-8);
  for (Eigen::Index t = 0; t < p_surface; ++t)
    if (terms_[static_cast<std::size_t>(t)].kind == analysis::TermKind::intercept) options.ridge(t) = 0.0;
  Eigen::MatrixXd model(n, p);
  model.leftCols(p_surface) = analysis::model_matrix(terms_, coded);
  for (Eigen::Index i = 0; i < n; ++i) {
    const double indicator = low[static_cast<std::size_t>(i)] ? 1.0 : 0.0;
    if (fidelity_terms_ > 0) model(i, p_surface) = indicator;
    for (int j = 0; j + 1 < fidelity_terms_; ++j) model(i, p_surface + 1 + j) = indicator * coded(i, j);
  }
  const analysis::LeastSquares solver(model, options);

  coefficients_.clear();
  usable_.clear();
  for (std::size_t ti = 0; ti < targets_.size(); ++ti) {
    const std::size_t nf = ys.front()[ti].size();
    Eigen::MatrixXd Y(n, static_cast<Eigen::Index>(nf));
    std::vector<bool> usable(nf, true);
    for (Eigen::Index i = 0; i < n; ++i)
      for (std::size_t j = 0; j < nf; ++j) {
        const double v = ys[static_cast<std::size_t>(i)][ti][j];
        if (!std::isfinite(v)) usable[j] = false;
        Y(i, static_cast<Eigen::Index>(j)) = std::isfinite(v) ? v : 0.0;
      }
    coefficients_.push_back(solver.solve_columns(Y));
    usable_.push_back(std::move(usable));
  }
  return true;
}

double CurveSurrogate::misfit(const std::vector<double>& coded) const {
  const Eigen::Map<const Eigen::VectorXd> point(coded.data(), static_cast<Eigen::Index>(coded.size()));
  const Eigen::RowVectorXd b = analysis::model_row(terms_, point);
  std::vector<TestMisfit> tests;
  for (std::size_t ti = 0; ti < targets_.size(); ++ti) {
    const Target& target = spec_.targets[static_cast<std::size_t>(targets_[ti])];
    // The large specimens' prediction: the fidelity terms are zero there.
    const Eigen::RowVectorXd f = b * coefficients_[ti].topRows(b.size());
    const std::size_t g = grids_[ti].size();
    engine::TestCurve c;
    c.confining_pressure_kPa = target.confining_pressure_kPa;
    c.axial_strain = grids_[ti];
    for (std::size_t j = 0; j < g; ++j) {
      c.deviator_stress_kPa.push_back(f(static_cast<Eigen::Index>(j)) * target.confining_pressure_kPa);
      c.volumetric_strain.push_back(f(static_cast<Eigen::Index>(g + j)));
    }
    std::map<std::string, double> responses;
    for (std::size_t r = 0; r < spec_.responses.size(); ++r)
      responses[spec_.responses[r]] = usable_[ti][2 * g + r] ? f(static_cast<Eigen::Index>(2 * g + r)) : kNaN;
    tests.push_back(test_misfit(c, responses, target, spec_));
  }
  return overall_misfit(tests);
}

std::string CurveSurrogate::description() const {
  const std::string form = order_ == analysis::ModelOrder::quadratic        ? "quadratic with interactions"
                           : order_ == analysis::ModelOrder::linear_squares ? "quadratic without interactions"
                                                                            : "linear";
  const std::string fidelity =
      low_points_ == 0 ? std::string()
      : fidelity_terms_ == 0
          ? fmt::format(" ({} of them on the small specimens, no large-specimen point yet to tell the fidelities apart)",
                        low_points_)
          : fmt::format(" ({} of them on the small specimens, told apart by a fidelity indicator{}; the prediction is "
                        "the large specimens')",
                        low_points_, fidelity_terms_ > 1 ? " and its products with the linear terms" : "");
  return fmt::format(
      "per confining pressure, the curves q/sigma3 and eps_v at {} strains and the {} responses, each a least-squares "
      "{} polynomial ({} terms) in the coded free parameters, fitted to {} DEM-evaluated points{}; the misfit is "
      "computed from the predicted curves",
      grids_.empty() ? 0 : grids_.front().size(), spec_.responses.size(), form, terms_.size(), points_, fidelity);
}

}  // namespace triaxcal::study::calibration
