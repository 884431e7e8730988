#include "engine/measure/middle_layers.hpp"

#include <algorithm>
#include <catch2/catch.hpp>
#include <cmath>
#include <functional>
#include <numbers>
#include <numeric>
#include <random>

#include "engine/core/errors.hpp"

using namespace triaxcal::engine;

namespace {

constexpr double kD = 0.0391, kH = 0.080;  // the reference specimen [m]
constexpr double kCx = 0.004, kCy = -0.003;  // an axis off the origin, to catch a hidden (0, 0)
constexpr double kDensity = 2650.0;

// Random spheres filling a cylinder (or box) of the reference size; overlaps
// do not matter to a purely kinematic measurement.
Particles random_cloud(SpecimenShape shape, int n, std::uint64_t seed) {
  std::mt19937_64 rng(seed);
  std::uniform_real_distribution<double> u(0.0, 1.0);
  Particles p;
  for (int i = 0; i < n; ++i) {
    const double r = 1.0e-3 + 0.6e-3 * u(rng);
    const double z = r + (kH - 2.0 * r) * u(rng);
    if (shape == SpecimenShape::cylinder) {
      const double rho = (0.5 * kD - r) * std::sqrt(u(rng)), theta = 2.0 * std::numbers::pi * u(rng);
      p.add({kCx + rho * std::cos(theta), kCy + rho * std::sin(theta), z}, r, kDensity);
    } else {
      const double half = 0.5 * kD - r;
      p.add({half * (2.0 * u(rng) - 1.0), half * (2.0 * u(rng) - 1.0), z}, r, kDensity);
    }
  }
  return p;
}

SpecimenFrame frame_of(SpecimenShape shape) {
  SpecimenFrame f;
  f.shape = shape;
  f.axis_x = shape == SpecimenShape::cylinder ? kCx : 0.0;
  f.axis_y = shape == SpecimenShape::cylinder ? kCy : 0.0;
  f.z_bottom = 0.0;
  f.z_top = kH;
  return f;
}

double rho_of(const Particles& p, std::size_t i) { return std::hypot(p.x[i] - kCx, p.y[i] - kCy); }

// Moves every centre radially so that the sphere's outer surface point
// moves as a membrane stretched by e(z): rho + r -> (1 + e)(rho + r), and
// z -> (1 + e_a) z. The image measurement must see exactly e and e_a.
void stretch_surface(Particles& p, double e_a, const std::function<double(double)>& e_of_z) {
  for (std::size_t i = 0; i < p.size(); ++i) {
    const double e = e_of_z(p.z[i]), rho = rho_of(p, i);
    const double scale = ((1.0 + e) * (rho + p.radius[i]) - p.radius[i]) / rho;
    p.x[i] = kCx + (p.x[i] - kCx) * scale;
    p.y[i] = kCy + (p.y[i] - kCy) * scale;
    p.z[i] *= 1.0 + e_a;
  }
}

// Index of each id in p (tests keep storage order, so id == index).
double mean_over(const std::vector<std::int64_t>& ids, const std::function<double(std::size_t)>& f) {
  double s = 0.0;
  for (auto id : ids) s += f(static_cast<std::size_t>(id));
  return s / static_cast<double>(ids.size());
}

}  // namespace

TEST_CASE("middle layers tag 11 layers over the middle 77 mm", "[measure]") {
  const auto p = random_cloud(SpecimenShape::cylinder, 4000, 1);
  const auto g = MiddleLayers::tag(p, frame_of(SpecimenShape::cylinder));
  REQUIRE(g.layer_count() == 11);
  CHECK(g.middle_layer_indices() == std::array<int, 3>{4, 5, 6});  // layers 5, 6, 7
  REQUIRE(g.plane_ids().size() == 12);
  // Plane particles sit around the planes 1.5 mm + k 7 mm (the end planes
  // lie within a particle radius of the platens, so their particles sit a
  // little inwards).
  for (int k = 1; k < 11; ++k) CHECK(g.plane_z0()[k] == Approx(0.0015 + 0.007 * k).margin(3e-4));
  CHECK(g.plane_z0()[0] == Approx(0.0015).margin(1e-3));
  CHECK(g.plane_z0()[11] == Approx(0.0785).margin(1e-3));
  for (const auto& layer : g.layer_tags()) {
    CHECK(layer.outer.size() > 10);
    CHECK(layer.size0 == Approx(0.5 * kD).margin(1.5e-3));  // the outer shell reaches the surface
  }
}

TEST_CASE("middle layers recover a prescribed affine membrane deformation exactly", "[measure]") {
  const double e_a = -0.03, e_r = 0.012;  // extension positive: shortening, bulging
  auto p = random_cloud(SpecimenShape::cylinder, 4000, 2);
  const auto g = MiddleLayers::tag(p, frame_of(SpecimenShape::cylinder));
  stretch_surface(p, e_a, [&](double) { return e_r; });
  const auto s = g.measure(p);
  const double e_v = (1.0 + e_a) * (1.0 + e_r) * (1.0 + e_r) - 1.0;
  for (const auto& layer : s.layers) {
    CHECK(layer.axial == Approx(-e_a).margin(1e-12));  // output: compression positive
    CHECK(layer.radial == Approx(-e_r).margin(1e-12));
    CHECK(layer.volumetric == Approx(-e_v).margin(1e-12));
  }
  CHECK(s.middle.axial == Approx(-e_a).margin(1e-12));
  CHECK(s.middle.radial == Approx(-e_r).margin(1e-12));
  CHECK(s.middle.volumetric == Approx(-e_v).margin(1e-12));
}

TEST_CASE("an affine map of the centres gives the envelope's strain", "[measure]") {
  // x' = (1 + e_r) x, y' = (1 + e_r) y, z' = (1 + e_a) z on the centres:
  // the axial strain is e_a exactly; the layer radius is mean(rho + r) and
  // the spheres keep their radius, so R / R0 - 1 = e_r mean(rho) / mean(rho + r).
  const double e_a = -0.05, e_r = 0.02;
  const auto p0 = random_cloud(SpecimenShape::cylinder, 4000, 3);
  const auto g = MiddleLayers::tag(p0, frame_of(SpecimenShape::cylinder));
  auto p = p0;
  for (std::size_t i = 0; i < p.size(); ++i) {
    p.x[i] = kCx + (1.0 + e_r) * (p.x[i] - kCx);
    p.y[i] = kCy + (1.0 + e_r) * (p.y[i] - kCy);
    p.z[i] *= 1.0 + e_a;
  }
  const auto s = g.measure(p);
  for (int k = 0; k < g.layer_count(); ++k) {
    const auto& ids = g.layer_tags()[k].outer;
    const double rho = mean_over(ids, [&](std::size_t i) { return rho_of(p0, i); });
    const double r = mean_over(ids, [&](std::size_t i) { return p0.radius[i]; });
    const double er = e_r * rho / (rho + r);
    CHECK(s.layers[k].axial == Approx(-e_a).margin(1e-12));
    CHECK(s.layers[k].radial == Approx(-er).margin(1e-12));
    CHECK(s.layers[k].volumetric == Approx(-((1.0 + e_a) * (1.0 + er) * (1.0 + er) - 1.0)).margin(1e-12));
    CHECK(-s.layers[k].radial < e_r);
  }
}

TEST_CASE("middle layers see a barrel: the middle bulges more than the ends", "[measure]") {
  // Membrane radial stretch e(z) = e_mid (1 - (2 (z - H/2) / H)²), no axial strain.
  const double e_mid = 0.04;
  auto e_of_z = [&](double z) {
    const double t = 2.0 * (z - 0.5 * kH) / kH;
    return e_mid * (1.0 - t * t);
  };
  const auto p0 = random_cloud(SpecimenShape::cylinder, 6000, 4);
  const auto g = MiddleLayers::tag(p0, frame_of(SpecimenShape::cylinder));
  auto p = p0;
  stretch_surface(p, 0.0, e_of_z);
  const auto s = g.measure(p);

  for (int k = 0; k < g.layer_count(); ++k) {
    // The equation averaged over the layer's outermost particles.
    const auto& ids = g.layer_tags()[k].outer;
    const double r0 = mean_over(ids, [&](std::size_t i) { return rho_of(p0, i) + p0.radius[i]; });
    const double r1 = mean_over(ids, [&](std::size_t i) {
      return (1.0 + e_of_z(p0.z[i])) * (rho_of(p0, i) + p0.radius[i]);
    });
    const double er = r1 / r0 - 1.0;
    CHECK(s.layers[k].radial == Approx(-er).margin(1e-12));
    CHECK(s.layers[k].axial == Approx(0.0).margin(1e-12));
    CHECK(s.layers[k].volumetric == Approx(-((1.0 + er) * (1.0 + er) - 1.0)).margin(1e-12));
  }
  // Bulging (extension) grows from the ends to the middle.
  const auto& l = s.layers;
  CHECK(-l[5].radial > -l[3].radial);
  CHECK(-l[3].radial > -l[1].radial);
  CHECK(-l[1].radial > -l[0].radial);
  CHECK(-s.middle.radial > -0.5 * (l[0].radial + l[10].radial));
  // The middle three layers span mid-height +- 10.5 mm; the parabola's mean
  // over that span is e_mid (1 - (10.5 / 40)² / 3).
  CHECK(-s.middle.radial == Approx(e_mid * (1.0 - std::pow(10.5 / 40.0, 2) / 3.0)).epsilon(0.01));
}

TEST_CASE("middle layers of a box take the mean of the two lateral strains", "[measure]") {
  const double e_a = -0.02, e_x = 0.01, e_y = 0.004;
  auto p = random_cloud(SpecimenShape::box, 4000, 5);
  const auto g = MiddleLayers::tag(p, frame_of(SpecimenShape::box));
  for (const auto& layer : g.layer_tags()) {
    for (const auto& side : layer.sides) CHECK(side.size() > 5);
    // A random cloud thins towards the faces, so the shell's mean face lies
    // about half a band inside them.
    CHECK(layer.size0 == Approx(kD).margin(4e-3));
    CHECK(layer.size0_y == Approx(kD).margin(4e-3));
  }
  // Each face of the box moves as a membrane: x + r -> (1 + e_x)(x + r) on +x.
  for (std::size_t i = 0; i < p.size(); ++i) {
    const double r = p.radius[i];
    p.x[i] = (1.0 + e_x) * p.x[i] + e_x * r * (p.x[i] > 0.0 ? 1.0 : -1.0);
    p.y[i] = (1.0 + e_y) * p.y[i] + e_y * r * (p.y[i] > 0.0 ? 1.0 : -1.0);
    p.z[i] *= 1.0 + e_a;
  }
  const auto s = g.measure(p);
  const double e_v = (1.0 + e_a) * (1.0 + e_x) * (1.0 + e_y) - 1.0;
  CHECK(s.middle.axial == Approx(-e_a).margin(1e-12));
  CHECK(s.middle.radial == Approx(-0.5 * (e_x + e_y)).margin(1e-12));
  CHECK(s.middle.volumetric == Approx(-e_v).margin(1e-12));
}

TEST_CASE("middle layers follow particles by id when storage is reordered", "[measure]") {
  auto p = random_cloud(SpecimenShape::cylinder, 3000, 6);
  const auto g = MiddleLayers::tag(p, frame_of(SpecimenShape::cylinder));
  stretch_surface(p, -0.01, [](double z) { return 0.001 + 0.1 * z; });
  const auto before = g.measure(p);
  std::vector<std::size_t> order(p.size());
  std::iota(order.begin(), order.end(), 0);
  std::shuffle(order.begin(), order.end(), std::mt19937_64(7));
  p.permute(order);
  const auto after = g.measure(p);
  for (int k = 0; k < g.layer_count(); ++k) {
    CHECK(after.layers[k].axial == Approx(before.layers[k].axial).margin(1e-13));
    CHECK(after.layers[k].radial == Approx(before.layers[k].radial).margin(1e-13));
  }
  const auto tagged = g.plane_ids()[3].front();
  for (auto& id : p.id)
    if (id == tagged) id = 1 << 30;  // a tagged particle disappears
  CHECK_THROWS_AS(g.measure(p), SimulationError);
}

TEST_CASE("middle layer settings out of range are refused", "[measure]") {
  const auto p = random_cloud(SpecimenShape::cylinder, 2000, 8);
  const auto f = frame_of(SpecimenShape::cylinder);
  CHECK_THROWS_AS(MiddleLayers::tag(p, f, {.layers = 10}), InputError);  // even
  CHECK_THROWS_AS(MiddleLayers::tag(p, f, {.layers = 1}), InputError);
  CHECK_THROWS_AS(MiddleLayers::tag(p, f, {.span_fraction = 1.2}), InputError);
  auto upside_down = f;
  std::swap(upside_down.z_bottom, upside_down.z_top);
  CHECK_THROWS_AS(MiddleLayers::tag(p, upside_down), InputError);
  const auto sparse = random_cloud(SpecimenShape::cylinder, 12, 9);
  CHECK_THROWS_WITH(MiddleLayers::tag(sparse, f), Catch::Matchers::Contains("fewer layers"));
  CHECK_NOTHROW(MiddleLayers::tag(p, f, {.layers = 5, .span_fraction = 0.9}));
}
