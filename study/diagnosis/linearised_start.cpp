// The joint least-squares start of a candidate's re-calibration
// (linearised_start.hpp).
#include "study/diagnosis/linearised_start.hpp"

#include <algorithm>
#include <cmath>
#include <stdexcept>

namespace triaxcal::study::diagnosis {

std::optional<LinearisedStart> linearised_start(const LinearisedStartInput& in) {
  const Eigen::Index n = in.residual.size();
  const Eigen::Index m = in.directions.cols();
  if (in.signature.size() != n || (m > 0 && in.directions.rows() != n) ||
      in.direction_index.size() != static_cast<std::size_t>(m) || in.direction_step.size() != static_cast<std::size_t>(m) ||
      in.point_coded.size() < in.signature_step_coded.size())
    throw std::invalid_argument("linearised_start: inconsistent sizes");
  // J^+ through the complete orthogonal decomposition: the minimum-norm
  // least-squares solution also when two base parameters act alike (J near
  // rank-deficient), where a plain QR solve divides by a vanishing pivot.
  // P v = v - J J^+ v, the projection off span(J).
  Eigen::CompleteOrthogonalDecomposition<Eigen::MatrixXd> cod;
  if (m > 0) cod.compute(in.directions);
  const auto project = [&](const Eigen::VectorXd& v) -> Eigen::VectorXd {
    return m > 0 ? (v - in.directions * cod.solve(v)).eval() : v;
  };
  const Eigen::VectorXd ps = project(in.signature);
  const double ps2 = ps.squaredNorm();
  const double dot = ps.dot(project(in.residual));
  // A part off the span below rounding (relative 1e-12) is none: the base
  // parameters could mimic the candidate wholly.
  if (!(ps2 > 1e-12 * in.signature.squaredNorm()) || (in.require_positive && !(dot > 0.0))) return std::nullopt;
  LinearisedStart out;
  out.amplitude = dot / ps2;
  out.coded = in.point_coded;
  const std::size_t base_size = in.point_coded.size() - in.signature_step_coded.size();
  if (m > 0) {
    const Eigen::VectorXd c = cod.solve((in.residual - out.amplitude * in.signature).eval());
    std::vector<double> move(base_size, 0.0);
    for (Eigen::Index j = 0; j < m; ++j) {
      const auto i = static_cast<std::size_t>(in.direction_index[static_cast<std::size_t>(j)]);
      if (i >= base_size) throw std::invalid_argument("linearised_start: a direction index beyond the base");
      move[i] += c(j) * in.direction_step[static_cast<std::size_t>(j)];
    }
    // The base move is held to kMaxBaseMove in coded units (its direction
    // kept): the linearisation is measured with steps of 0.3 and is not to
    // be trusted far beyond; 0.5 is the search's own first trust radius.
    double largest = 0.0;
    for (double d : move) largest = std::max(largest, std::abs(d));
    const double scale = largest > kMaxBaseMove ? kMaxBaseMove / largest : 1.0;
    for (std::size_t i = 0; i < base_size; ++i) out.coded[i] += scale * move[i];
  }
  for (std::size_t j = 0; j < in.signature_step_coded.size(); ++j)
    out.coded[base_size + j] += out.amplitude * in.signature_step_coded[j];
  for (double& x : out.coded) {
    if (!std::isfinite(x)) return std::nullopt;
    x = std::clamp(x, -1.0, 1.0);
  }
  return out;
}

}  // namespace triaxcal::study::diagnosis
