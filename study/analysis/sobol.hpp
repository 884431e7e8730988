#pragma once
// Variance-based (Sobol) sensitivity indices for independent inputs uniform
// on the coded cube [-1, 1]^k (uniform over each factor's [min, max]).
// With the ANOVA decomposition y = f0 + sum_i f_i(c_i) + sum_{i<j} f_ij + ...,
// V = Var y, V_i = Var f_i, V_ij = Var f_ij:
//   S_i = V_i / V,  S_ij = V_ij / V,  S_Ti = E[Var(y | c_~i)] / V
// (Sobol 1993; Saltelli et al. 2010, Comput. Phys. Commun. 181, 259).
//
// Monte Carlo (any callable): base matrices A, B (N x k), A_B^i = A with
// column i from B, B_A^i = B with column i from A; all values are centred by
// the mean of f(A), f(B) (the estimators are shift-invariant in expectation;
// centring lowers their variance):
//   V      = variance of the 2N values f(A), f(B)
//   V_i    = mean f(B) (f(A_B^i) - f(A))                 Saltelli 2010, Table 2 (b)
//   V_Ti   = mean (f(A) - f(A_B^i))^2 / 2                Jansen 1999
//   V^c_ij = mean f(B_A^i) f(A_B^j) - f(A) f(B)          Saltelli 2002: B_A^i and A_B^j share
//            c_i, c_j only, so E[.] = Var E[y | c_i, c_j]
//   S_ij   = V^c_ij / V - S_i - S_j
// Cost: N (k + 2) evaluations, N (2k + 2) with second order. Uncertainty: the
// bootstrap standard error (Archer et al. 1997): the N rows (A, B and the
// mixed matrices of one row together) resampled with replacement, all
// indices recomputed, standard deviation over the resamples. The points are
// pseudo-random (not quasi-random) so that this error is honest.
//
// Exact, for a quadratic surface in coded variables
//   y = b0 + sum b_i c_i + sum b_ii c_i^2 + sum_{i<j} b_ij c_i c_j,
// with E[c] = 0, E[c^2] = 1/3, E[c^3] = 0, E[c^4] = 1/5, so Var c = 1/3 and
// Var c^2 = 1/5 - 1/9 = 4/45:
//   f0    = b0 + sum b_ii / 3
//   f_i   = b_i c_i + b_ii (c_i^2 - 1/3)   (Cov(c, c^2) = 0)  => V_i  = b_i^2 / 3 + 4 b_ii^2 / 45
//   f_ij  = b_ij c_i c_j                    (E[c_i c_j | c_i] = 0) => V_ij = b_ij^2 / 9
//   V = sum V_i + sum V_ij,  S_Ti = (V_i + sum_{j != i} V_ij) / V.
#include <cstdint>
#include <functional>
#include <string>

#include "study/analysis/eigen.hpp"

#include "study/analysis/quadratic_form.hpp"
#include "study/analysis/response_surface.hpp"

namespace triaxcal::study::analysis {

struct SobolIndices {
  int k = 0;
  double mean = 0.0;      // f0
  double variance = 0.0;  // V
  Eigen::VectorXd first_order;   // S_i
  Eigen::VectorXd total;         // S_Ti
  Eigen::MatrixXd second_order;  // S_ij, symmetric, NaN on the diagonal; empty if not computed
  // One standard error per index (bootstrap); 0 for exact indices.
  Eigen::VectorXd first_order_se;
  Eigen::VectorXd total_se;
  Eigen::MatrixXd second_order_se;
  bool exact = false;
  long n_base = 0;         // N
  long n_evaluations = 0;  // calls of f
  int n_bootstrap = 0;
  std::string note;  // e.g. "the function does not vary: indices undefined"
};

struct SobolOptions {
  long n = 8192;            // N, base sample size
  bool second_order = true;
  int bootstrap = 200;      // resamples for the standard errors (0: none, NaN errors)
  std::uint64_t seed = 1;   // fixes A, B and the resamples
};

using CodedFunction = std::function<double(const Eigen::VectorXd&)>;

// f takes a point of [-1, 1]^k (map it to the function's own inputs inside f).
SobolIndices sobol_indices_mc(const CodedFunction& f, int k, const SobolOptions& options = {});
SobolIndices sobol_indices_mc(const ResponseSurface& s, const SobolOptions& options = {});

SobolIndices sobol_indices_exact(const QuadraticForm& q);
SobolIndices sobol_indices_exact(const ResponseSurface& s);

}  // namespace triaxcal::study::analysis
