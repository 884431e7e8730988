#include "engine/neighbor/neighbor_list.hpp"

#include <algorithm>
#include <cmath>

namespace triaxcal::engine {

void NeighborList::build(const Particles& p, double skin, int threads) {
  const std::size_t n = p.size();
  double r_max = 0.0;
  for (double r : p.radius) r_max = std::max(r_max, r);
  grid_.build(p, 2.0 * r_max + skin);
  const auto& dims = grid_.dims();
  const auto& cstart = grid_.cell_start();
  const auto& cparts = grid_.cell_particles();

  // Candidates of particle i with a larger index, sorted by index: a
  // deterministic list whatever the thread count.
  auto collect = [&](std::size_t i, std::vector<std::uint32_t>& out) {
    out.clear();
    const auto c = grid_.coords_of(p.x[i], p.y[i], p.z[i]);
    for (int dz = -1; dz <= 1; ++dz) {
      const int iz = c[2] + dz;
      if (iz < 0 || iz >= dims[2]) continue;
      for (int dy = -1; dy <= 1; ++dy) {
        const int iy = c[1] + dy;
        if (iy < 0 || iy >= dims[1]) continue;
        for (int dx = -1; dx <= 1; ++dx) {
          const int ix = c[0] + dx;
          if (ix < 0 || ix >= dims[0]) continue;
          const std::uint32_t cell = grid_.index(ix, iy, iz);
          for (std::uint32_t k = cstart[cell]; k < cstart[cell + 1]; ++k) {
            const std::uint32_t j = cparts[k];
            if (j <= i) continue;
            const double ddx = p.x[i] - p.x[j], ddy = p.y[i] - p.y[j], ddz = p.z[i] - p.z[j];
            const double reach = p.radius[i] + p.radius[j] + skin;
            if (ddx * ddx + ddy * ddy + ddz * ddz < reach * reach) out.push_back(j);
          }
        }
      }
    }
    std::sort(out.begin(), out.end());
  };

  // Pass 1: count; pass 2: fill. Both parallel over i.
  std::vector<std::uint32_t> count(n + 1, 0);
#pragma omp parallel num_threads(threads)
  {
    std::vector<std::uint32_t> buf;
#pragma omp for schedule(static)
    for (std::size_t i = 0; i < n; ++i) {
      collect(i, buf);
      count[i + 1] = static_cast<std::uint32_t>(buf.size());
    }
  }
  std::vector<std::uint32_t> offset(n + 1, 0);
  for (std::size_t i = 0; i < n; ++i) offset[i + 1] = offset[i] + count[i + 1];
  const std::size_t np = offset[n];
  std::vector<std::uint32_t> first(np), partner(np);
  std::vector<double> sx(np, 0.0), sy(np, 0.0), sz(np, 0.0), mx(np, 0.0), my(np, 0.0), mz(np, 0.0);

  const bool have_old = offset_.size() == n + 1;
#pragma omp parallel num_threads(threads)
  {
    std::vector<std::uint32_t> buf;
#pragma omp for schedule(static)
    for (std::size_t i = 0; i < n; ++i) {
      collect(i, buf);
      std::copy(buf.begin(), buf.end(), partner.begin() + offset[i]);
      std::fill(first.begin() + offset[i], first.begin() + offset[i + 1], static_cast<std::uint32_t>(i));
      if (!have_old) continue;
      // Carry history over: both ranges are sorted by partner, so merge.
      std::uint32_t a = offset_[i];
      const std::uint32_t a_end = offset_[i + 1];
      for (std::uint32_t k = offset[i]; k < offset[i + 1]; ++k) {
        while (a < a_end && partner_[a] < partner[k]) ++a;
        if (a < a_end && partner_[a] == partner[k]) {
          sx[k] = sx_[a]; sy[k] = sy_[a]; sz[k] = sz_[a];
          mx[k] = mx_[a]; my[k] = my_[a]; mz[k] = mz_[a];
        }
      }
    }
  }
  offset_.swap(offset);
  first_.swap(first);
  partner_.swap(partner);
  sx_.swap(sx); sy_.swap(sy); sz_.swap(sz);
  mx_.swap(mx); my_.swap(my); mz_.swap(mz);

  // Reverse index: for each j, the pairs it is second in, ascending.
  rev_offset_.assign(n + 1, 0);
  for (std::uint32_t j : partner_) ++rev_offset_[j + 1];
  for (std::size_t i = 0; i < n; ++i) rev_offset_[i + 1] += rev_offset_[i];
  rev_pair_.resize(partner_.size());
  std::vector<std::uint32_t> fill(rev_offset_.begin(), rev_offset_.end() - 1);
  for (std::uint32_t k = 0; k < partner_.size(); ++k) rev_pair_[fill[partner_[k]]++] = k;

  x0_ = p.x;
  y0_ = p.y;
  z0_ = p.z;
  ++builds_;
}

PairHistoryArrays NeighborList::history_arrays() {
  return {sx_.data(), sy_.data(), sz_.data(), mx_.data(), my_.data(), mz_.data()};
}

double NeighborList::max_displacement(const Particles& p, int threads) const {
  if (x0_.size() != p.size()) return INFINITY;
  double worst = 0.0;
  bool not_finite = false;
  const std::size_t n = p.size();
#pragma omp parallel for num_threads(threads) schedule(static) reduction(max : worst) reduction(|| : not_finite)
  for (std::size_t i = 0; i < n; ++i) {
    const double dx = p.x[i] - x0_[i], dy = p.y[i] - y0_[i], dz = p.z[i] - z0_[i];
    const double d2 = dx * dx + dy * dy + dz * dz;
    worst = std::max(worst, d2);
    not_finite = not_finite || !std::isfinite(d2);
  }
  return not_finite ? NAN : std::sqrt(worst);
}

}  // namespace triaxcal::engine
