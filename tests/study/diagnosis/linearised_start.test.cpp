// The joint least-squares start of a candidate's re-calibration
// (study/diagnosis/linearised_start.hpp): on a model that is exactly
// linear, one step recovers the base move and the candidate's amplitude.
#include "study/diagnosis/linearised_start.hpp"

#include <catch2/catch.hpp>
#include <random>

using triaxcal::study::diagnosis::linearised_start;
using triaxcal::study::diagnosis::LinearisedStartInput;

namespace {

Eigen::VectorXd random_vector(std::mt19937_64& rng, Eigen::Index n) {
  std::normal_distribution<double> g(0.0, 1.0);
  Eigen::VectorXd v(n);
  for (Eigen::Index i = 0; i < n; ++i) v(i) = g(rng);
  return v;
}

LinearisedStartInput linear_model(double amplitude, double shift_0, double shift_1) {
  std::mt19937_64 rng(42);
  LinearisedStartInput in;
  const Eigen::Index n = 60;
  in.directions.resize(n, 2);
  in.directions.col(0) = random_vector(rng, n);
  in.directions.col(1) = random_vector(rng, n);
  // The signature shares a part with the first direction, as a candidate
  // that trades off against the sliding friction does.
  in.signature = 0.7 * in.directions.col(0) + random_vector(rng, n);
  in.direction_index = {0, 1};
  in.direction_step = {0.3, -0.3};
  in.point_coded = {0.1, 0.7, -1.0};  // the candidate off at coded -1, its probe at 0
  in.signature_step_coded = {1.0};
  // residual = J c + a s, with c the move in units of each column's step.
  in.residual = in.directions.col(0) * shift_0 + in.directions.col(1) * shift_1 + amplitude * in.signature;
  return in;
}

}  // namespace

TEST_CASE("linearised start: an exactly linear model gives back its base move and amplitude", "[diagnosis]") {
  const auto in = linear_model(0.8, 0.5, -0.5);
  const auto start = linearised_start(in);
  REQUIRE(start);
  CHECK(start->amplitude == Approx(0.8).margin(1e-9));
  REQUIRE(start->coded.size() == 3);
  CHECK(start->coded[0] == Approx(0.1 + 0.5 * 0.3).margin(1e-9));
  CHECK(start->coded[1] == Approx(0.7 + (-0.5) * (-0.3)).margin(1e-9));
  // The candidate at 0.8 of the coded way from its off value to its probe.
  CHECK(start->coded[2] == Approx(-1.0 + 0.8 * 1.0).margin(1e-9));
}

TEST_CASE("linearised start: a long base move is held to 0.5 coded and the point clipped to the bounds", "[diagnosis]") {
  auto in = linear_model(1.6, 5.0, 2.5);  // moves 1.5 and -0.75 coded
  in.point_coded[0] = 0.8;
  const auto start = linearised_start(in);
  REQUIRE(start);
  // Scaled by 0.5 / 1.5, the direction kept: +0.5 (clipped at 1) and -0.25.
  CHECK(start->coded[0] == 1.0);
  CHECK(start->coded[1] == Approx(0.7 - 0.25).margin(1e-9));
  // The candidate's own move is not held: -1 + 1.6.
  CHECK(start->coded[2] == Approx(0.6).margin(1e-9));
}

TEST_CASE("linearised start: two base parameters that act alike share the move", "[diagnosis]") {
  auto in = linear_model(0.8, 0.0, 0.0);
  in.directions.col(1) = in.directions.col(0);  // J rank-deficient
  in.direction_step = {0.3, 0.3};
  in.residual = in.directions.col(0) * 0.4 + 0.8 * in.signature;
  const auto start = linearised_start(in);
  REQUIRE(start);
  CHECK(start->amplitude == Approx(0.8).margin(1e-9));
  // The minimum-norm split of 0.4 steps: 0.2 each, 0.06 coded.
  CHECK(start->coded[0] == Approx(0.1 + 0.06).margin(1e-9));
  CHECK(start->coded[1] == Approx(0.7 + 0.06).margin(1e-9));
}

TEST_CASE("linearised start: none when the signature points against the residual", "[diagnosis]") {
  auto in = linear_model(-0.5, 0.2, 0.1);
  CHECK_FALSE(linearised_start(in));
  // and none when the signature lies in the base directions' span
  in = linear_model(0.8, 0.5, -0.5);
  in.signature = in.directions.col(1) * 2.0;
  CHECK_FALSE(linearised_start(in));
}

TEST_CASE("linearised start: without base directions the candidate takes the whole residual", "[diagnosis]") {
  auto in = linear_model(0.4, 0.0, 0.0);
  in.directions.resize(in.residual.size(), 0);
  in.direction_index.clear();
  in.direction_step.clear();
  const auto start = linearised_start(in);
  REQUIRE(start);
  CHECK(start->amplitude == Approx(0.4).margin(1e-9));
  CHECK(start->coded[0] == 0.1);
  CHECK(start->coded[1] == 0.7);
}

TEST_CASE("linearised start: a later step may take the candidate back", "[diagnosis]") {
  auto in = linear_model(-0.5, 0.2, 0.1);
  in.point_coded = {0.1, 0.7, 0.0};  // a linearised point with the candidate at its probe
  in.require_positive = false;
  const auto start = linearised_start(in);
  REQUIRE(start);
  CHECK(start->amplitude == Approx(-0.5).margin(1e-9));
  CHECK(start->coded[2] == Approx(-0.5).margin(1e-9));
  CHECK(start->coded[0] == Approx(0.1 + 0.2 * 0.3).margin(1e-9));
}

TEST_CASE("linearised start: inconsistent sizes are refused", "[diagnosis]") {
  auto in = linear_model(0.8, 0.5, -0.5);
  in.direction_step.pop_back();
  CHECK_THROWS_AS(linearised_start(in), std::invalid_argument);
}
