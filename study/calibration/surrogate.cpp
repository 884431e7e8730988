#include "study/calibration/surrogate.hpp"

#include <cmath>
#include <fmt/core.h>
#include <limits>

namespace triaxcal::study::calibration {
namespace {
constexpr double kNaN = std::numeric_limits<double>::quiet_NaN();

// Terms of a polynomial in k variables: constant, linear, then (when asked)
// pure squares and two-factor interactions.
std::vector<std::vector<int>> polynomial_terms(int k, bool squares, bool interactions) {
  std::vector<std::vector<int>> t;
  t.push_back(std::vector<int>(static_cast<std::size_t>(k), 0));
  for (int i = 0; i < k; ++i) {
    auto p = t.front();
    p[static_cast<std::size_t>(i)] = 1;
    t.push_back(p);
  }
  if (squares)
    for (int i = 0; i < k; ++i) {
      auto p = t.front();
      p[static_cast<std::size_t>(i)] = 2;
      t.push_back(p);
    }
  if (interactions)
    for (int i = 0; i < k; ++i)
      for (int j = i + 1; j < k; ++j) {
        auto p = t.front();
        p[static_cast<std::size_t>(i)] = p[static_cast<std::size_t>(j)] = 1;
        t.push_back(p);
      }
  return t;
}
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

Eigen::RowVectorXd CurveSurrogate::basis(const std::vector<double>& x) const {
  Eigen::RowVectorXd b(static_cast<Eigen::Index>(powers_.size()));
  for (std::size_t t = 0; t < powers_.size(); ++t) {
    double v = 1.0;
    for (std::size_t i = 0; i < x.size(); ++i)
      for (int p = 0; p < powers_[t][i]; ++p) v *= x[i];
    b(static_cast<Eigen::Index>(t)) = v;
  }
  return b;
}

bool CurveSurrogate::fit(const std::vector<Evaluation>& evaluations, const std::vector<double>& centre, double radius) {
  const int k = static_cast<int>(spec_.free.size());
  // The evaluations with every fitted target done, averaged over seeds.
  std::vector<std::vector<double>> xs;
  std::vector<std::vector<std::vector<double>>> ys;  // [point][target] features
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
  }
  points_ = static_cast<int>(xs.size());
  if (points_ < k + 2) return false;

  // As many terms as the points support with a few degrees of freedom to
  // spare for the noise: full quadratic, then squares without
  // interactions, then linear.
  const int full = 1 + k + k + k * (k - 1) / 2;
  if (points_ >= full + 3) powers_ = polynomial_terms(k, true, true);
  else if (points_ >= 1 + 2 * k + 2) powers_ = polynomial_terms(k, true, false);
  else powers_ = polynomial_terms(k, false, false);

  const Eigen::Index n = points_, p = static_cast<Eigen::Index>(powers_.size());
  Eigen::MatrixXd X(n, p);
  Eigen::VectorXd w = Eigen::VectorXd::Ones(n);
  for (Eigen::Index i = 0; i < n; ++i) {
    const auto& x = xs[static_cast<std::size_t>(i)];
    X.row(i) = basis(x);
    if (!centre.empty()) {
      double d2 = 0.0;
      for (std::size_t j = 0; j < x.size(); ++j) d2 += (x[j] - centre[j]) * (x[j] - centre[j]);
      const double r = std::max(radius, 0.25);
      w(i) = 1.0 / (1.0 + d2 / (r * r));
    }
  }
  // A small ridge on the non-constant terms keeps nearly collinear points
  // (a local search clustering its verifications) from blowing up the fit.
  const Eigen::MatrixXd Xw = w.asDiagonal() * X;
  Eigen::MatrixXd A = X.transpose() * Xw;
  for (Eigen::Index j = 1; j < p; ++j) A(j, j) += 1e-8 * std::max(1.0, A(j, j));
  const auto solver = A.ldlt();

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
    coefficients_.push_back(solver.solve(Xw.transpose() * Y));
    usable_.push_back(std::move(usable));
  }
  return true;
}

double CurveSurrogate::misfit(const std::vector<double>& coded) const {
  const Eigen::RowVectorXd b = basis(coded);
  std::vector<TestMisfit> tests;
  for (std::size_t ti = 0; ti < targets_.size(); ++ti) {
    const Target& target = spec_.targets[static_cast<std::size_t>(targets_[ti])];
    const Eigen::RowVectorXd f = b * coefficients_[ti];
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
  const int k = static_cast<int>(spec_.free.size());
  const std::string form = static_cast<int>(powers_.size()) == 1 + 2 * k + k * (k - 1) / 2 ? "quadratic with interactions"
                           : static_cast<int>(powers_.size()) == 1 + 2 * k                 ? "quadratic without interactions"
                                                                                           : "linear";
  return fmt::format(
      "per confining pressure, the curves q/sigma3 and eps_v at {} strains and the {} responses, each a least-squares "
      "{} polynomial ({} terms) in the coded free parameters, fitted to {} DEM-evaluated points; the misfit is "
      "computed from the predicted curves",
      grids_.empty() ? 0 : grids_.front().size(), spec_.responses.size(), form, powers_.size(), points_);
}

}  // namespace triaxcal::study::calibration
