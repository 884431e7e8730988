#include "study/analysis/quadratic_form.hpp"

#include <limits>
#include <stdexcept>
#include <vector>


namespace triaxcal::study::analysis {

QuadraticForm quadratic_form(const ResponseSurface& s) {
  const int k = s.k();
  QuadraticForm q;
  q.g = Eigen::VectorXd::Zero(k);
  q.A = Eigen::MatrixXd::Zero(k, k);
  for (const auto& co : s.coefficients) {
    switch (co.term.kind) {
      case TermKind::intercept: q.b0 = co.estimate; break;
      case TermKind::linear: q.g[co.term.i] = co.estimate; break;
      case TermKind::square: q.A(co.term.i, co.term.i) = co.estimate; break;
      case TermKind::interaction:
        q.A(co.term.i, co.term.j) = q.A(co.term.j, co.term.i) = 0.5 * co.estimate;
        break;
    }
  }
  return q;
}

Range range_over_cube(const QuadraticForm& q) {
  const int k = static_cast<int>(q.g.size());
  if (k > 10) throw std::invalid_argument("range_over_cube: more than 10 factors");
  Range r;
  r.min = std::numeric_limits<double>::infinity();
  r.max = -r.min;
  auto consider = [&](const Eigen::VectorXd& c) {
    const double v = q(c);
    if (v < r.min) { r.min = v; r.argmin = c; }
    if (v > r.max) { r.max = v; r.argmax = c; }
  };
  long faces = 1;
  for (int i = 0; i < k; ++i) faces *= 3;
  std::vector<int> state(k);  // 0: -1, 1: +1, 2: free
  for (long f = 0; f < faces; ++f) {
    long code = f;
    std::vector<int> free;
    Eigen::VectorXd c = Eigen::VectorXd::Zero(k);
    for (int i = 0; i < k; ++i) {
      state[i] = static_cast<int>(code % 3);
      code /= 3;
      if (state[i] == 2) free.push_back(i);
      else c[i] = state[i] == 0 ? -1.0 : 1.0;
    }
    if (!free.empty()) {
      const auto m = static_cast<Eigen::Index>(free.size());
      Eigen::MatrixXd H(m, m);
      Eigen::VectorXd rhs(m);
      for (Eigen::Index a = 0; a < m; ++a) {
        rhs[a] = -q.g[free[a]];
        for (int i = 0; i < k; ++i)
          if (state[i] != 2) rhs[a] -= 2.0 * q.A(free[a], i) * c[i];
        for (Eigen::Index b = 0; b < m; ++b) H(a, b) = 2.0 * q.A(free[a], free[b]);
      }
      const Eigen::FullPivLU<Eigen::MatrixXd> lu(H);
      if (!lu.isInvertible()) continue;
      const Eigen::VectorXd cf = lu.solve(rhs);
      bool inside = true;
      for (Eigen::Index a = 0; a < m; ++a) inside = inside && cf[a] >= -1.0 && cf[a] <= 1.0;
      if (!inside) continue;
      for (Eigen::Index a = 0; a < m; ++a) c[free[a]] = cf[a];
    }
    consider(c);
  }
  return r;
}

}  // namespace triaxcal::study::analysis
