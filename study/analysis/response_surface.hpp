#pragma once
// Response surfaces (docs/design.md section 7, issue 5): a least-squares
// polynomial in coded variables (coded.hpp) fitted to the runs of a study,
// with the statistics a paper reports for it.
//
//   y = X b + e,  X the model matrix (model_terms.hpp), e ~ N(0, sigma^2 I)
//   b = argmin |y - X b|^2                        (column-pivoted Householder QR)
//   Cov(b) = s^2 (X^T X)^-1,  s^2 = SSE / (n - p) (or the pure-error mean square)
//   t_j = b_j / se_j,  p_j = 2 P(T > |t_j|), T ~ t(dof)
//   CI_j = b_j +- t_{(1+conf)/2, dof} se_j
//   R^2 = 1 - SSE / SST,  R^2_adj = 1 - (SSE / (n - p)) / (SST / (n - 1))
//   PRESS = sum_i (e_i / (1 - h_ii))^2, h = diag X (X^T X)^-1 X^T,
//   Q^2 = 1 - PRESS / SST   (leave-one-out without refitting)
// With replicates (samples sharing a design point, different seeds; m groups):
//   SS_PE = sum_g sum_{i in g} (y_i - ybar_g)^2,  dof_PE = n - m
//   SS_LOF = SSE - SS_PE,  dof_LOF = m - p
//   F = (SS_LOF / dof_LOF) / (SS_PE / dof_PE),  p = P(F(dof_LOF, dof_PE) > F)
// (Montgomery, Design and Analysis of Experiments, sections 10.3 and 11.4.)
//
// A design that cannot estimate a term drops it (term_selection.hpp) and a
// statistic that has no degrees of freedom is NaN; fitting never throws on
// data, only on inconsistent sizes.
#include <cstdint>
#include <string>
#include <vector>

#include "study/analysis/eigen.hpp"

#include "study/analysis/coded.hpp"
#include "study/analysis/model_terms.hpp"
#include "study/analysis/term_selection.hpp"

namespace triaxcal::study::analysis {

// The runs of one response at one confining pressure.
struct Samples {
  std::vector<std::string> factor_names;  // k names (may be empty: x1, x2, ...)
  Eigen::MatrixXd x;                      // n points x k factors, natural units
  Eigen::VectorXd y;                      // n responses
  // Replicate group of each sample (same design point, another seed); may
  // be empty. Samples with equal x rows are replicates whatever their ids;
  // samples sharing an id are replicates too (a note says so if their x differ).
  std::vector<std::int64_t> group;
};

// Which variance the coefficients' standard errors use.
enum class ErrorBasis {
  residual,    // SSE / (n - p): the usual choice (pure error and lack of fit pooled)
  pure_error,  // SS_PE / dof_PE: the scatter between seeds alone (needs replicates)
};

struct FitOptions {
  ModelOrder order = ModelOrder::quadratic;  // the largest model the fit may use
  std::vector<FactorRange> ranges;           // coding; empty: each factor's observed [min, max]
  double confidence = 0.95;                  // of the coefficient intervals
  // When the model that the design supports leaves no residual degree of
  // freedom, step down (quadratic -> linear+interactions -> linear) to the
  // first order that leaves one; false keeps the saturated model (NaN tests).
  bool keep_residual_dof = true;
  ErrorBasis error = ErrorBasis::residual;
  double alias_tolerance = 1e-8;  // see select_estimable_terms
};

struct Coefficient {
  Term term;
  std::string label;      // "1", "mu", "mu*mu_r", "mu^2"
  double estimate = 0.0;  // coded units: response change per half-range
  double std_error = 0.0;
  double t = 0.0;
  double p_value = 0.0;
  double ci_low = 0.0;
  double ci_high = 0.0;
};

struct ResponseSurface {
  std::vector<FactorRange> ranges;  // the coding, one per factor
  ModelOrder requested_order = ModelOrder::quadratic;
  ModelOrder order = ModelOrder::quadratic;  // the order actually fitted
  std::vector<Coefficient> coefficients;     // the kept terms, hierarchical order
  std::vector<DroppedTerm> dropped;          // terms of the requested order not fitted, with why
  Eigen::MatrixXd covariance;                // Cov(b), p x p (NaN without error dof)
  Eigen::VectorXd residuals;                 // y - X b, per used sample
  Eigen::VectorXd leverage;                  // h_ii, per used sample

  int n_samples = 0;      // samples used (finite x and y)
  int n_discarded = 0;    // samples with a non-finite x or y, left out
  int n_groups = 0;       // distinct design points (replicate groups)
  int n_parameters = 0;   // p
  int dof_residual = 0;   // n - p

  double sse = 0.0, sst = 0.0;
  double r2 = 0.0, r2_adj = 0.0;
  double press = 0.0, q2 = 0.0;
  double residual_se = 0.0;  // sqrt(SSE / (n - p))

  ErrorBasis error_basis = ErrorBasis::residual;
  double error_variance = 0.0;  // s^2 behind the coefficient statistics
  int dof_error = 0;            // its degrees of freedom (the t tests' dof)

  bool has_replicates = false;  // some group has two or more samples
  double ss_pure_error = 0.0;
  int dof_pure_error = 0;
  double pure_error_sd = 0.0;   // sqrt(SS_PE / dof_PE)
  double ss_lack_of_fit = 0.0;
  int dof_lack_of_fit = 0;
  double lack_of_fit_f = 0.0;
  double lack_of_fit_p = 0.0;   // NaN without replicates or without LOF dof

  bool rank_deficient = false;  // the requested model was not estimable as a whole
  bool no_error_dof = false;    // dof_error == 0: tests, intervals and s are NaN
  std::vector<std::string> notes;  // what was reduced or left undefined, and why

  int k() const { return static_cast<int>(ranges.size()); }
  std::vector<std::string> factor_names() const;
  // The coefficient of a term, or nullptr when the term was not fitted.
  const Coefficient* find(const Term& t) const;
  // Prediction at a point in coded / natural units (NaN with no coefficients).
  double predict_coded(const Eigen::VectorXd& c) const;
  double predict(const Eigen::VectorXd& x) const;
};

ResponseSurface fit_response_surface(const Samples& samples, const FitOptions& options = {});

}  // namespace triaxcal::study::analysis
