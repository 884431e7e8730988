#pragma once
// The graphic method of coupled effects (docs/design.md section 1, step 3): on a
// pairwise grid, the response against factor A, one curve per level of
// factor B (means over seeds). Parallel curves: the pair is not coupled.
//
// Cell means m_ba (B level b, A level a), grand mean m.., row and column
// means m_b., m_.a. The additive (parallel) part is m_b. + m_.a - m..; what
// is left, g_ba = m_ba - m_b. - m_.a + m.., is the non-parallel part:
//   non_parallelism = sum g_ba^2 / sum (m_ba - m..)^2   in [0, 1]
// 0 for parallel curves, 1 when the grid's variation is all non-parallel (in
// a balanced two-way layout: the interaction's share of the cell-mean sum of
// squares). NaN for an incomplete grid or a flat response.
// With replicates, the two-way ANOVA test of the A x B interaction, as a
// general linear test (valid for unequal cell counts):
//   F = ((SSE_add - SSE_cell) / ((n_a - 1)(n_b - 1))) / (SSE_cell / (n - n_a n_b))
// SSE_cell the scatter about the cell means, SSE_add the residual of the
// additive model y = mu + alpha_a + beta_b (least squares). This test needs
// no polynomial shape, unlike the surface's b_ij.
#include <string>
#include <vector>

#include "study/analysis/eigen.hpp"

#include "study/analysis/response_surface.hpp"

namespace triaxcal::study::analysis {

struct InteractionCurve {
  double b_level = 0.0;
  Eigen::VectorXd mean;   // per A level, NaN for an empty cell
  Eigen::VectorXd sd;     // sample standard deviation over seeds (NaN with < 2)
  Eigen::VectorXi count;  // samples per cell
  double slope = 0.0;     // least-squares slope of the means against A (natural units)
};

struct InteractionPlot {
  std::string factor_a, factor_b;
  std::vector<double> a_levels, b_levels;  // ascending
  std::vector<InteractionCurve> curves;    // one per B level
  bool complete = false;                   // every cell has a sample
  double non_parallelism = 0.0;
  double interaction_f = 0.0, interaction_p = 0.0;  // NaN without replicates or an incomplete grid
  int dof_interaction = 0, dof_error = 0;
  std::string note;
};

// a, b, y: one value per sample (failed runs: a NaN y is skipped).
InteractionPlot interaction_plot(const Eigen::VectorXd& a, const Eigen::VectorXd& b,
                                 const Eigen::VectorXd& y, const std::string& name_a = "A",
                                 const std::string& name_b = "B");

// The pair (i = A, j = B) of a study's samples: the samples whose other
// factors are at `base` (relative tolerance tol), as a pairwise grid holds them.
InteractionPlot interaction_plot(const Samples& samples, int i, int j, const Eigen::VectorXd& base,
                                 double tol = 1e-9);

}  // namespace triaxcal::study::analysis
