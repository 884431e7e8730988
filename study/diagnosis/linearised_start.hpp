#pragma once
// Where a candidate's re-calibration also starts: the joint least-squares
// fit of the linearised model at the base answer. The signatures step
// (diagnose.hpp, step 4) measures the residual r = recorded - base, one
// direction per base free parameter (J, its columns the change of the
// normalised curves for a coded step) and the candidate's signature s at
// its probe value. Linearised, the model with the candidate at amplitude a
// of its probe and the base moved by J c predicts base + J c + a s, so the
// best joint move solves min |r - J c - a s|^2: a = <P s, P r> / |P s|^2
// with P the projection off J's span (the amplitude the score reports),
// then c = J^+ (r - a s), the base move c_j times each
// direction's coded step, held to kMaxBaseMove. Why it is needed: a candidate that trades off
// against a base parameter (asperity wear or end restraint against the
// sliding friction: the base took mu down or up to mimic them) fits best
// with that parameter moved back, which a line through the base answer
// along the candidate's own parameter never reaches; a search started
// there stopped in the base's valley ("improved by less than 1 % in 4
// verifications", bench/README.md). This is one Gauss-Newton step, a
// starting point for the search and nothing more: the DEM is not linear in
// the parameters, and the search judges the point by its DEM runs.
#include <optional>
#include <vector>

#include <Eigen/Dense>

namespace triaxcal::study::diagnosis {

// The largest move of a base parameter in one step, coded units.
inline constexpr double kMaxBaseMove = 0.5;

struct LinearisedStartInput {
  Eigen::MatrixXd directions;         // J: one column per measured base direction
  std::vector<int> direction_index;   // for each column, the index of its base free parameter
  std::vector<double> direction_step; // for each column, its coded step
  Eigen::VectorXd residual;           // r = recorded - the model at `point_coded`
  Eigen::VectorXd signature;          // s = probe run - base
  // The point the step starts from, coded in [-1, 1]: the base parameters
  // then the candidate's (the base answer with the candidate off, for the
  // first step).
  std::vector<double> point_coded;
  // For each candidate parameter, its coded probe value less its coded off
  // value: the move the signature was measured for.
  std::vector<double> signature_step_coded;
  // The first step from the base answer needs a > 0 (a candidate that would
  // make the fit worse gets none); a later step from a linearised point may
  // take the candidate back (a < 0).
  bool require_positive = true;
};

struct LinearisedStart {
  double amplitude = 0.0;     // a, in units of the probe
  std::vector<double> coded;  // base parameters then the candidate's, coded and clipped to [-1, 1]
};

// Empty when the signature has no part off J's span, (require_positive)
// points against the residual, or the step is not finite. Later steps from the point reached (the
// chord method: the same J and s, the residual measured there) correct the
// first for the model's curvature.
std::optional<LinearisedStart> linearised_start(const LinearisedStartInput& in);

}  // namespace triaxcal::study::diagnosis
