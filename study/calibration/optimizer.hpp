#pragma once
// NLopt on the coded box [-1, 1]^k: a global search (DIRECT-L) and a bounded
// derivative-free local search (BOBYQA) from several starts. Failures of
// NLopt (roundoff, a forced stop) are reported with the best point reached,
// never thrown.
#include <functional>
#include <string>
#include <vector>

namespace triaxcal::study::calibration {

struct Minimum {
  std::vector<double> x;  // coded
  double value = 0.0;
  std::string algorithm;
  std::string note;        // an NLopt failure, when there was one
};

using CodedFunction = std::function<double(const std::vector<double>&)>;

// Global (DIRECT-L, max_global evaluations), then BOBYQA from the global
// answer and from each of `starts` (max_local evaluations each); the best.
// Within the box [lower, upper] (coded; a trust region), starts clamped into it.
Minimum minimise_multistart(const CodedFunction& f, const std::vector<double>& lower, const std::vector<double>& upper,
                            const std::vector<std::vector<double>>& starts, int max_global = 3000, int max_local = 600);

// BOBYQA alone from `start`, at most max_evaluations calls of f (the direct
// mode, where each call is DEM runs). initial_step in coded units.
Minimum minimise_local(const CodedFunction& f, const std::vector<double>& start, int max_evaluations,
                       double initial_step = 0.4, double relative_tolerance = 1e-3);

}  // namespace triaxcal::study::calibration
