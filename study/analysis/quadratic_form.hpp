#pragma once
// A fitted surface as a quadratic form in coded variables,
//   y(c) = b0 + g^T c + c^T A c,   A_ii = b_ii,  A_ij = A_ji = b_ij / 2,
// and its exact range over the coded cube [-1, 1]^k.
#include "study/analysis/eigen.hpp"

#include "study/analysis/response_surface.hpp"

namespace triaxcal::study::analysis {

struct QuadraticForm {
  double b0 = 0.0;
  Eigen::VectorXd g;  // linear coefficients b_i (0 where not fitted)
  Eigen::MatrixXd A;  // symmetric; terms not fitted are 0

  double operator()(const Eigen::VectorXd& c) const { return b0 + g.dot(c) + c.dot(A * c); }
};

QuadraticForm quadratic_form(const ResponseSurface& s);

struct Range {
  double min = 0.0, max = 0.0;
  Eigen::VectorXd argmin, argmax;  // coded points where they are reached
  double width() const { return max - min; }
};

// The exact minimum and maximum over [-1, 1]^k. A continuous function on a
// box reaches its extremes at a stationary point of its restriction to the
// relative interior of some face; a face fixes each coordinate at -1, +1 or
// leaves it free (3^k faces). On a face with free set F the stationary point
// solves 2 A_FF c_F = -(g_F + 2 A_FX c_X); a singular A_FF has no isolated
// stationary point there, and its extremes lie on lower faces, which are
// enumerated too. Cost 3^k small solves: fine for the k <= 10 of a DEM study;
// throws std::invalid_argument beyond.
Range range_over_cube(const QuadraticForm& q);

}  // namespace triaxcal::study::analysis
