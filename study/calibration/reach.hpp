#pragma once
// What the searched box reaches (issue 14): where a calibration cannot fit
// its recordings, the evidence of what the model can do. Over the points
// verified on the design's specimens, the range of each response at each
// fitted pressure, and, between the lowest and the highest fitted pressure,
// the largest and smallest difference r(low) - r(high) (for a friction
// angle, its fall with pressure), each beside the recorded value. The error
// bar is one run's packing scatter, from the replicate runs at the answer:
// with runs at n >= 2 seeds there, the sample standard deviation of the
// response at each pressure, and sqrt(sd_low^2 + sd_high^2) for a
// difference, the two pressures' packings being independent (NaN without
// replicates).
#include <string>
#include <vector>

#include "study/calibration/calibration.hpp"

namespace triaxcal::study::calibration {

struct ResponseReach {
  std::string response;
  double confining_pressure_kPa = 0.0;
  double lowest = 0.0, highest = 0.0;  // over the verified points (NaN: none has it)
  double at_answer = 0.0;              // mean over the answer's seeds
  double recorded = 0.0;               // NaN: the recording has none
  double run_scatter = 0.0;            // sd of one run at the answer (NaN: no replicates)
  int points = 0;
};

struct DifferenceReach {
  std::string response;
  double low_kPa = 0.0, high_kPa = 0.0;
  double largest = 0.0, smallest = 0.0;  // of r(low) - r(high) over the verified points
  std::vector<double> largest_at;        // the free values (key units) of the largest
  double at_answer = 0.0;
  double recorded = 0.0;
  double run_scatter = 0.0;  // of one run's difference at the answer
  int points = 0;
};

struct Reach {
  std::vector<ResponseReach> responses;      // spec.responses order, then fitted pressure
  std::vector<DifferenceReach> differences;  // spec.responses order (empty with one fitted test)
};

// From the result's history (verified, i.e. high-fidelity, evaluations with
// every run ok) and its replicate evaluation at the answer.
Reach reach_of(const CalibrationSpec& spec, const CalibrationResult& result);

}  // namespace triaxcal::study::calibration
