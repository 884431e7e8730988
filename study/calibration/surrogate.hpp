#pragma once
// The calibration's surrogate (issue 6): a model of the CURVES, not of the
// misfit. For each fitted test, the features q/sigma3 and eps_v on a fixed
// strain grid and the responses are each fitted by a least-squares
// polynomial in the coded free parameters (quadratic with interactions when
// the points allow it, else fewer terms), and the misfit of a candidate is
// computed from the predicted curves exactly as for a DEM run. The basis and
// the solver are the response surfaces' (analysis/model_terms.hpp,
// analysis/least_squares.hpp).
//
// Why the curves: each curve value is a smooth, nearly linear function of
// the parameters over a calibration's range, so a quadratic fits it well
// from few points and its DEM noise averages out; the misfit is a sum of
// squares of those values, with a narrow valley and a kink at its minimum
// that a quadratic of the misfit itself fits badly. Modelling per test
// (per confining pressure) keeps each pressure's own dependence.
#include <string>
#include <vector>

#include "study/analysis/eigen.hpp"

#include "study/analysis/model_terms.hpp"
#include "study/calibration/calibration.hpp"

namespace triaxcal::study::calibration {

// The features of one run of a target: q/sigma3 on the grid, eps_v on the
// grid, then spec.responses (NaN where missing).
std::vector<double> features_of(const TestRun& run, const std::vector<double>& grid, const CalibrationSpec& spec);

class CurveSurrogate {
 public:
  // targets: the fitted targets' indices; grids: their strain grids.
  CurveSurrogate(const CalibrationSpec& spec, std::vector<int> targets, std::vector<std::vector<double>> grids);

  // Fits to the successful evaluations (every fitted target ok). Returns
  // false when there are too few points (fewer than free + 2). With a
  // centre (coded) and a radius, points are weighted by 1/(1 + (d/r)^2),
  // d their distance from the centre, r = max(radius, 0.25): the fit is
  // best where the search is, without forgetting the points far away.
  bool fit(const std::vector<Evaluation>& evaluations, const std::vector<double>& centre = {}, double radius = 0.0);

  // Points on the small specimens (Evaluation::fidelity low) are fitted
  // with a fidelity indicator (calibration.hpp, "Multi-fidelity").
  //
  // Predicted overall misfit at coded x, on the design's own specimens.
  [[nodiscard]] double misfit(const std::vector<double>& coded) const;
  [[nodiscard]] int terms() const { return static_cast<int>(terms_.size()); }
  [[nodiscard]] int points() const { return points_; }
  [[nodiscard]] std::string description() const;

 private:
  const CalibrationSpec& spec_;
  std::vector<int> targets_;
  std::vector<std::vector<double>> grids_;
  analysis::ModelOrder order_ = analysis::ModelOrder::linear;
  std::vector<analysis::Term> terms_;         // model_terms(free parameters, order_)
  std::vector<Eigen::MatrixXd> coefficients_;  // per target: terms x features
  std::vector<std::vector<bool>> usable_;     // per target and feature: fitted (finite everywhere)
  int points_ = 0;
  int low_points_ = 0;      // of them, on the small specimens (multi-fidelity)
  int fidelity_terms_ = 0;  // indicator (1), then its products with the linear terms (k more)
};

}  // namespace triaxcal::study::calibration
