// The joint least-squares start of a candidate's re-calibration
// (linearised_start.hpp).
#include "study/diagnosis/linearised_start.hpp"

#include <algorithm>
#include <stdexcept>

namespace triaxcal::study::diagnosis {

std::optional<LinearisedStart> linearised_start(const LinearisedStartInput& in) {
  const Eigen::Index n = in.residual.size();
  const Eigen::Index m = in.directions.cols();
  if (in.signature.size() != n || (m > 0 && in.directions.rows() != n) ||
      in.direction_index.size() != static_cast<std::size_t>(m) || in.direction_step.size() != static_cast<std::size_t>(m) ||
      in.point_coded.size() < in.signature_step_coded.size())
    throw std::invalid_argument("linearised_start: inconsistent sizes");
  // P: the projection off span(J), through J's thin QR.
  Eigen::MatrixXd q(n, 0);
  Eigen::HouseholderQR<Eigen::MatrixXd> qr;
  if (m > 0) {
    qr.compute(in.directions);
    q = qr.householderQ() * Eigen::MatrixXd::Identity(n, m);
  }
  const auto project = [&](const Eigen::VectorXd& v) -> Eigen::VectorXd {
    return m > 0 ? (v - q * (q.transpose() * v)).eval() : v;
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
    const Eigen::VectorXd c = qr.solve((in.residual - out.amplitude * in.signature).eval());
    for (Eigen::Index j = 0; j < m; ++j) {
      const auto i = static_cast<std::size_t>(in.direction_index[static_cast<std::size_t>(j)]);
      if (i >= base_size) throw std::invalid_argument("linearised_start: a direction index beyond the base");
      out.coded[i] += c(j) * in.direction_step[static_cast<std::size_t>(j)];
    }
  }
  for (std::size_t j = 0; j < in.signature_step_coded.size(); ++j)
    out.coded[base_size + j] += out.amplitude * in.signature_step_coded[j];
  for (double& x : out.coded) x = std::clamp(x, -1.0, 1.0);
  return out;
}

}  // namespace triaxcal::study::diagnosis
