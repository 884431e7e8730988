// Expanding a design (study/design.hpp) into its points and runs.
#include <cmath>
#include <limits>
#include <random>
#include <set>

#include <fmt/core.h>

#include "engine/core/errors.hpp"
#include "engine/params/parameter_table.hpp"
#include "engine/protocol/spec_access.hpp"
#include "study/design.hpp"

namespace triaxcal::study {
namespace {

using engine::InputError;

// A plan of more points than this is a mistake in the design (a factorial
// of 10 factors at 4 levels is a million DEM runs per seed and pressure);
// design_points refuses to enumerate it rather than exhaust memory.
constexpr std::uint64_t kMaxPoints = 1'000'000;

std::uint64_t saturating_product(std::uint64_t a, std::uint64_t b) {
  if (a != 0 && b > std::numeric_limits<std::uint64_t>::max() / a)
    return std::numeric_limits<std::uint64_t>::max();
  return a * b;
}

std::string where(const Design& d, int line = 0) {
  return line > 0 ? fmt::format("{}:{}", d.path, line) : d.path;
}

void require_plan(const Design& d) {
  if (d.kind == DesignKind::calibrate || d.kind == DesignKind::diagnose)
    throw InputError(
        fmt::format("{}: study.kind = \"{}\" has no fixed set of points: the {} verb chooses its runs",
                    where(d), to_string(d.kind), to_string(d.kind)));
}

DesignPoint base_point(const Design& d) {
  DesignPoint p;
  for (const auto& f : d.factors) p.values[f.key] = f.base;
  return p;
}

// Appends `p` unless an identical point is already there.
class PointList {
 public:
  void add(DesignPoint p) {
    if (seen_.insert(p.values).second) points_.push_back(std::move(p));
  }
  std::vector<DesignPoint> take() { return std::move(points_); }

 private:
  std::set<std::map<std::string, double>> seen_;
  std::vector<DesignPoint> points_;
};

std::vector<DesignPoint> oat_points(const Design& d) {
  PointList out;
  out.add(base_point(d));
  for (const auto& f : d.factors)
    for (const double level : f.levels) {
      DesignPoint p = base_point(d);
      p.values[f.key] = level;
      out.add(std::move(p));
    }
  return out.take();
}

// The pairs a pairwise design crosses: those listed, else every pair in
// factor order.
std::vector<std::pair<const Factor*, const Factor*>> crossed_pairs(const Design& d) {
  auto factor = [&](const std::string& key) -> const Factor* {
    for (const auto& f : d.factors)
      if (f.key == key) return &f;
    throw InputError(fmt::format("{}: study.pairs: {} is not a factor of this design", where(d), key));
  };
  std::vector<std::pair<const Factor*, const Factor*>> pairs;
  if (!d.pairs.empty()) {
    for (const auto& [a, b] : d.pairs) pairs.emplace_back(factor(a), factor(b));
  } else {
    for (std::size_t i = 0; i < d.factors.size(); ++i)
      for (std::size_t j = i + 1; j < d.factors.size(); ++j) pairs.emplace_back(&d.factors[i], &d.factors[j]);
  }
  return pairs;
}

std::vector<DesignPoint> pairwise_points(const Design& d) {
  PointList out;
  for (const auto& [a, b] : crossed_pairs(d))
    for (const double la : a->levels)
      for (const double lb : b->levels) {
        DesignPoint p = base_point(d);
        p.values[a->key] = la;
        p.values[b->key] = lb;
        out.add(std::move(p));
      }
  return out.take();
}

std::uint64_t factorial_count(const Design& d) {
  std::uint64_t n = 1;
  for (const auto& f : d.factors) n = saturating_product(n, f.levels.size());
  return n;
}

// The full grid, the first factor varying slowest.
std::vector<DesignPoint> factorial_points(const Design& d) {
  const std::uint64_t n = factorial_count(d);
  if (n > kMaxPoints)
    throw InputError(
        fmt::format("{}: the factorial grid has {} points, more than the {} triaxcal enumerates; "
                    "use fewer factors or levels (or kind = \"lhs\")",
                    where(d), n, kMaxPoints));
  PointList out;
  std::vector<std::size_t> index(d.factors.size(), 0);
  for (std::uint64_t k = 0; k < n; ++k) {
    DesignPoint p;
    for (std::size_t j = 0; j < d.factors.size(); ++j)
      p.values[d.factors[j].key] = d.factors[j].levels[index[j]];
    out.add(std::move(p));
    for (std::size_t j = d.factors.size(); j-- > 0;) {
      if (++index[j] < d.factors[j].levels.size()) break;
      index[j] = 0;
    }
  }
  return out.take();
}

// FNV-1a, 64 bits: a stable hash of the design name (std::hash is not
// specified, so its value may change with the standard library).
std::uint64_t name_hash(std::string_view s) {
  std::uint64_t h = 0xcbf29ce484222325ull;
  for (const unsigned char c : s) h = (h ^ c) * 0x100000001b3ull;
  return h;
}

// A uniform double in [0, 1) from the top 53 bits (the standard
// distributions are implementation-defined; the plan must not be).
double unit_uniform(std::mt19937_64& rng) { return static_cast<double>(rng() >> 11) * 0x1.0p-53; }

// Latin hypercube (McKay, Beckman & Conover 1979): each factor's [min, max]
// is cut into `samples` equal strata; sample i of factor j lies in stratum
// perm_j[i], uniformly within it, so every stratum of every factor holds
// exactly one sample. perm_j is a Fisher-Yates shuffle (the modulo bias of
// rng() % (i + 1) is below 1e-15 for any plausible sample count). Integer
// keys are rounded to the nearest whole number, which can merge samples.
std::vector<DesignPoint> lhs_points(const Design& d) {
  const auto n = static_cast<std::size_t>(d.samples);
  if (n < 2)
    throw InputError(fmt::format("{}: study.samples must be at least 2 for kind = \"lhs\"", where(d)));
  std::mt19937_64 rng(name_hash(d.name));
  std::vector<DesignPoint> raw(n);
  for (const auto& f : d.factors) {
    const double lo = f.levels.front(), hi = f.levels.back();
    std::vector<std::size_t> stratum(n);
    for (std::size_t i = 0; i < n; ++i) stratum[i] = i;
    for (std::size_t i = n - 1; i > 0; --i) std::swap(stratum[i], stratum[rng() % (i + 1)]);
    const bool integer = engine::parameter(f.key).kind == engine::ParameterKind::integer;
    for (std::size_t i = 0; i < n; ++i) {
      double v =
          lo + (hi - lo) * (static_cast<double>(stratum[i]) + unit_uniform(rng)) / static_cast<double>(n);
      v = std::min(std::max(v, lo), hi);
      if (integer) v = std::min(std::max(std::round(v), lo), hi);
      raw[i].values[f.key] = v;
    }
  }
  PointList out;
  for (auto& p : raw) out.add(std::move(p));
  return out.take();
}

}  // namespace

std::vector<DesignPoint> design_points(const Design& design) {
  require_plan(design);
  switch (design.kind) {
    case DesignKind::oat:
      return oat_points(design);
    case DesignKind::pairwise:
      return pairwise_points(design);
    case DesignKind::factorial:
      return factorial_points(design);
    case DesignKind::lhs:
      return lhs_points(design);
    case DesignKind::calibrate:
    case DesignKind::diagnose:
      break;
  }
  return {};
}

std::uint64_t point_count(const Design& design) {
  require_plan(design);
  if (design.kind == DesignKind::factorial) return factorial_count(design);
  return design_points(design).size();
}

std::uint64_t run_count(const Design& design) {
  return saturating_product(saturating_product(point_count(design), design.confining_pressures_kPa.size()),
                            design.seeds.size());
}

void check_max_runs(const Design& design) {
  // calibrate and diagnose choose their runs as they go: for them max_runs
  // is a budget their verbs enforce.
  if (design.max_runs <= 0 || design.kind == DesignKind::calibrate || design.kind == DesignKind::diagnose)
    return;
  const std::uint64_t points = point_count(design);
  const std::uint64_t runs = run_count(design);
  if (runs > static_cast<std::uint64_t>(design.max_runs))
    throw InputError(
        fmt::format("{}: study.max_runs: the plan has {} runs ({} points x {} confining pressures x "
                    "{} seeds), more than max_runs = {}",
                    where(design, design.max_runs_line), runs, points, design.confining_pressures_kPa.size(),
                    design.seeds.size(), design.max_runs));
}

std::vector<RunSpec> expand_runs(const Design& design) {
  check_max_runs(design);
  const std::vector<DesignPoint> points = design_points(design);
  std::vector<RunSpec> runs;
  runs.reserve(points.size() * design.confining_pressures_kPa.size() * design.seeds.size());
  for (std::size_t p = 0; p < points.size(); ++p)
    for (const double pressure : design.confining_pressures_kPa)
      for (const std::uint64_t seed : design.seeds) {
        RunSpec r;
        r.point = static_cast<int>(p);
        r.spec = design.base;
        for (const auto& [key, value] : points[p].values) engine::set_parameter(r.spec, key, value);
        engine::set_parameter(r.spec, "test.confining_pressure_kPa", pressure);
        engine::set_parameter(r.spec, "run.seed", static_cast<double>(seed));
        r.values = points[p].values;
        r.seed = seed;
        r.confining_pressure_kPa = pressure;
        r.key = run_key(r.spec);
        runs.push_back(std::move(r));
      }
  return runs;
}

}  // namespace triaxcal::study
