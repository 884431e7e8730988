#pragma once
// A drained triaxial test as curves against axial strain: the common form
// of a simulation's output and a laboratory recording (docs/design.md sections
// 5 and 6). Sign convention: compression and contraction positive;
// strains are fractions; stresses in kPa as in the recording format.
#include <string>
#include <vector>

namespace triaxcal::engine {

struct TestCurve {
  double confining_pressure_kPa = 0.0;
  std::vector<double> axial_strain;         // eps_a
  std::vector<double> deviator_stress_kPa;  // q = sigma1 - sigma3
  std::vector<double> volumetric_strain;    // eps_v, contraction positive
  std::vector<double> radial_strain;        // eps_r (may be empty), contraction positive
  std::string measurement = "global";       // "global" or "middle_layers"

  [[nodiscard]] std::size_t size() const { return axial_strain.size(); }
};

}  // namespace triaxcal::engine
