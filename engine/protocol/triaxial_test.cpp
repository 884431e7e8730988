#include "engine/protocol/triaxial_test.hpp"

#include <algorithm>
#include <chrono>
#include <cmath>
#include <filesystem>
#include <fmt/core.h>
#include <memory>
#include <numbers>

#include "engine/core/errors.hpp"
#include "engine/io/vtk_writer.hpp"
#include "engine/measure/middle_layers.hpp"
#include "engine/protocol/consolidation.hpp"
#include "engine/protocol/psd.hpp"
#include "engine/protocol/specimen.hpp"
#include "engine/protocol/time_step.hpp"
#include "engine/protocol/triaxial_cell.hpp"

namespace triaxcal::engine {
namespace {

// Ends a run once its packing is prepared (prepare_packing).
struct PreparedOnly {};

// Consolidation is judged on stresses averaged over windows this many
// servo time constants long (a servo corrects `relaxation` of its error a
// step, so its time constant is 1 / relaxation steps).
constexpr double kWindowServoTimes = 10.0;
// Progress callbacks per phase.
constexpr int kProgressCalls = 200;

double solid_volume(const Particles& p) {
  double v = 0.0;
  for (double r : p.radius) v += 4.0 / 3.0 * std::numbers::pi * r * r * r;
  return v;
}

struct MiddleRegion {
  double z_lo, z_hi;
};

bool in_middle(const Vec3& c, const void* ctx) {
  const auto* r = static_cast<const MiddleRegion*>(ctx);
  return c.z >= r->z_lo && c.z < r->z_hi;
}

// The porosity search (specimen.porosity_tolerance > 0) tries at most this
// many preparation frictions: the two ends of its bracket and a few
// false-position steps (porosity rises smoothly with the friction).
constexpr int kMaxPorosityTrials = 8;

class TestRun {
 public:
  TestRun(const TriaxialSpec& spec, const TriaxialOptions& options, bool stop_at_shear_start = false)
      : spec_(spec), options_(options), stop_at_shear_start_(stop_at_shear_start),
        preparation_friction_(spec.preparation_friction) {}

  TriaxialResult run();

 private:
  void step();
  std::unique_ptr<TriaxialCell> make_cell(const Packing* packing) const;
  void build(Particles particles, const Packing* packing);
  Packing prepare();
  Packing prepare_to_porosity();
  void grow();
  // A new simulation of `start` at rest, and the result's specimen fields.
  void load(const Packing& start);
  // Both consolidation passes (run()).
  void consolidate_twice();
  void consolidate(const char* phase);
  [[nodiscard]] double porosity_now() const;
  void shear();
  void report(const char* phase, double fraction, double ea = 0.0, double q = 0.0);
  void check_cancelled() const {
    if (options_.cancelled && options_.cancelled()) throw RunCancelled();
  }
  ShearRow sample(double h0, double v0, const MiddleLayers& gauge, double time0);

  const TriaxialSpec& spec_;
  const TriaxialOptions& options_;
  bool stop_at_shear_start_;
  double preparation_friction_;      // growth and first consolidation pass
  std::uint64_t search_steps_ = 0;   // steps of the porosity search's rejected trials
  std::unique_ptr<TriaxialCell> cell_;
  std::unique_ptr<Simulation> sim_;
  TriaxialResult result_;
  std::vector<std::size_t> id_to_index_;  // storage index of each particle id
  double size_ratio_ = 1.0;               // particle radius now / final radius
  bool grown_here_ = false;               // the packing was grown (now or in the cache)
  StageTimers growth_timers_;             // stage times of the growth simulation
  int last_report_ = -1;
  std::vector<double> wall_friction_in_shear_;  // each wall's friction as built (build())
};

void TestRun::step() {
  cell_->update(*sim_);
  sim_->step();
  if (options_.vtk_every > 0 && sim_->steps_done() % options_.vtk_every == 0)
    write_vtk_snapshot(fmt::format("{}/particles_{:09d}.vtk", options_.vtk_dir, sim_->steps_done()),
                       sim_->particles());
}

void TestRun::report(const char* phase, double fraction, double ea, double q) {
  const int tick = static_cast<int>(fraction * kProgressCalls);
  if (tick == last_report_) return;
  last_report_ = tick;
  if (options_.progress) options_.progress({phase, fraction, sim_->steps_done(), ea, q});
}

// Radius expansion from placement size to full size in the fixed cell.
void TestRun::grow() {
  const int n = spec_.growth_steps;
  const double start = kPlacementSizeRatio;
  last_report_ = -1;
  for (int s = 1; s <= n; ++s) {
    // Linear growth of the size ratio from `start` to 1.
    const double before = start + (1.0 - start) * (s - 1) / n;
    const double after = start + (1.0 - start) * s / n;
    sim_->scale_radii(after / before);
    step();
    if (s % 100 == 0) {
      check_cancelled();
      report("growth", static_cast<double>(s) / n);
    }
  }
}

// Servo-controlled isotropic consolidation to sigma3 until every wall's
// window-mean stress is within the tolerance, in two successive windows
// (ConsolidationMonitor); a wall left without particles ends it at once.
void TestRun::consolidate(const char* phase) {
  const double s3 = spec_.confining_pressure;
  cell_->attach_servos(*sim_, s3, true, s3);
  const std::size_t walls = sim_->walls().size();
  ConsolidationCriteria criteria;
  criteria.target_stress = s3;
  criteria.tolerance = spec_.consolidation_tolerance;
  criteria.window_steps = std::max(50L, std::lround(kWindowServoTimes / spec_.servo.relaxation));
  std::vector<std::string> names;
  for (std::size_t w = 0; w < walls; ++w) {
    names.push_back(sim_->walls()[w].name);
    criteria.contact_patience.push_back(consolidation_contact_patience(
        cell_->crossing_distance(*sim_, w), spec_.servo.max_speed, sim_->settings().time_step));
  }
  ConsolidationMonitor monitor(std::move(names), std::move(criteria));
  last_report_ = -1;
  // The budget covers growth and consolidation together.
  const std::uint64_t growth = grown_here_ ? static_cast<std::uint64_t>(spec_.growth_steps) : 0;
  const std::uint64_t budget =
      static_cast<std::uint64_t>(spec_.max_preparation_steps) - std::min<std::uint64_t>(growth, spec_.max_preparation_steps);
  std::vector<ConsolidationMonitor::WallReading> readings(walls);
  while (true) {
    if (sim_->steps_done() >= budget)
      throw SimulationError(fmt::format(
          "{} did not hold sigma3 = {:.1f} kPa within {:.1f} % after {} steps (run.max_preparation_steps);"
          " last window's stresses:{}",
          phase, s3 / 1e3, 100 * spec_.consolidation_tolerance, spec_.max_preparation_steps,
          monitor.window_means_text()));
    step();
    // Stresses on every wall: platens on the cross-section, lateral on their area.
    const double area = cell_->cross_section(*sim_);
    readings[kBottomPlaten].stress = sim_->walls()[kBottomPlaten].normal_force / area;
    readings[kTopPlaten].stress = sim_->walls()[kTopPlaten].normal_force / area;
    const auto lateral = cell_->lateral_stresses(*sim_);
    for (std::size_t k = 0; k < lateral.size(); ++k) readings[TriaxialCell::first_lateral() + k].stress = lateral[k];
    for (std::size_t w = 0; w < walls; ++w) {
      readings[w].contacts = sim_->walls()[w].contacts;
      readings[w].crossing_distance = cell_->crossing_distance(*sim_, w);
    }
    const std::size_t windows_before = monitor.windows_done();
    const ConsolidationMonitor::State state = monitor.add_step(readings);
    if (state == ConsolidationMonitor::State::unreachable)
      throw SimulationError(fmt::format("{} cannot reach sigma3 = {:.1f} kPa: {} (after {} steps; last window's stresses:{})",
                                        phase, s3 / 1e3, monitor.reason(), sim_->steps_done(),
                                        monitor.window_means_text()));
    if (monitor.windows_done() == windows_before) continue;
    result_.consolidated_wall_stress = monitor.window_means();
    check_cancelled();
    report(phase, static_cast<double>(sim_->steps_done()) / static_cast<double>(budget));
    if (state == ConsolidationMonitor::State::consolidated) return;
  }
}

ShearRow TestRun::sample(double h0, double v0, const MiddleLayers& gauge, double time0) {
  const Simulation& sim = *sim_;
  ShearRow r;
  r.time_s = sim.time() - time0;
  const double h = cell_->height(sim), v = cell_->volume(sim);
  r.axial_strain = (h0 - h) / h0;
  r.volumetric_strain = (v0 - v) / v0;
  // (1 - eps_v) = (1 - eps_a)(1 - eps_r)² for a right prism of changing section.
  r.radial_strain = 1.0 - std::sqrt((1.0 - r.volumetric_strain) / (1.0 - r.axial_strain));
  const MiddleLayerStrains m = gauge.measure(sim.particles());
  r.middle_axial_strain = m.middle.axial;
  r.middle_volumetric_strain = m.middle.volumetric;
  r.middle_radial_strain = m.middle.radial;
  r.sigma1_kPa = cell_->axial_stress(sim) / 1e3;
  r.sigma3_kPa = cell_->confining_stress(sim) / 1e3;
  r.deviator_kPa = r.sigma1_kPa - r.sigma3_kPa;
  // Love-Weber stress of the middle three layers (between their bounding planes).
  const auto mid = gauge.middle_layer_indices();
  const auto& planes = gauge.plane_ids();
  // The engine re-sorts particles in memory as they move: map ids afresh.
  const Particles& now = sim.particles();
  for (std::size_t i = 0; i < now.size(); ++i) id_to_index_[static_cast<std::size_t>(now.id[i])] = i;
  auto plane_z = [&](int k) {
    // The tagged plane particles' current mean height.
    const Particles& p = sim.particles();
    double z = 0.0;
    for (std::int64_t id : planes[static_cast<std::size_t>(k)]) z += p.z[id_to_index_[static_cast<std::size_t>(id)]];
    return z / static_cast<double>(planes[static_cast<std::size_t>(k)].size());
  };
  MiddleRegion region{plane_z(mid[0]), plane_z(mid[2] + 1)};
  const double mid_volume = cell_->cross_section(sim) * (region.z_hi - region.z_lo);
  const auto fm = sim.contact_force_moment(&in_middle, &region);
  const double sxx = fm[0] / mid_volume, syy = fm[4] / mid_volume, szz = fm[8] / mid_volume;
  r.middle_deviator_kPa = (szz - 0.5 * (sxx + syy)) / 1e3;
  r.middle_mean_stress_kPa = (sxx + syy + szz) / 3.0 / 1e3;
  r.porosity = 1.0 - solid_volume(sim.particles()) / v;
  r.coordination = sim.coordination_number();
  const double p_mean = (r.sigma1_kPa + 2.0 * r.sigma3_kPa) / 3.0 * 1e3;
  r.inertial_number = p_mean > 0.0 ? spec_.axial_strain_rate * result_.d50 *
                                         std::sqrt(spec_.material.density / p_mean)
                                   : INFINITY;
  return r;
}

void TestRun::shear() {
  Simulation& sim = *sim_;
  const double s3 = spec_.confining_pressure;
  cell_->attach_servos(sim, s3, false, 0.0);
  sim.set_local_damping(spec_.local_damping);
  sim.particle_contact().friction = spec_.material.sliding_friction;
  // Every wall's own friction (consolidate_twice() left the locking walls
  // without it).
  for (std::size_t w = 0; w < sim.walls().size(); ++w) sim.walls()[w].coefficients.friction = wall_friction_in_shear_[w];
  // Asperity wear acts in shear only (build() leaves it out of the
  // preparation): a laboratory specimen's grains come to shear unworn,
  // while the DEM preparation (radius growth at the preparation friction,
  // two consolidation passes) slides its contacts in ways no laboratory
  // preparation does. Every contact starts shear with zero frictional work,
  // and the packing and the state at shear do not depend on the wear keys.
  const ContactCoefficients with_wear = particle_pair_coefficients(spec_.material);
  sim.particle_contact().friction_damage = with_wear.friction_damage;
  sim.particle_contact().inverse_wear_energy = with_wear.inverse_wear_energy;
  const double h0 = cell_->height(sim), v0 = cell_->volume(sim);
  cell_->update(sim);

  SpecimenFrame frame;
  frame.shape = spec_.shape;
  frame.axis_x = cell_->centre_x();
  frame.axis_y = cell_->centre_y();
  frame.z_bottom = std::get<PlaneGeometry>(sim.walls()[kBottomPlaten].geometry).point.z;
  frame.z_top = std::get<PlaneGeometry>(sim.walls()[kTopPlaten].geometry).point.z;
  MiddleLayerSettings layers;
  layers.layers = spec_.middle_layers;
  layers.span_fraction = spec_.middle_span_fraction;
  const MiddleLayers gauge = MiddleLayers::tag(sim.particles(), frame, layers);
  // Ids are 0..n-1 (sample() refreshes the map: storage order changes).
  const Particles& p = sim.particles();
  id_to_index_.assign(p.size(), 0);
  for (std::size_t i = 0; i < p.size(); ++i) id_to_index_[static_cast<std::size_t>(p.id[i])] = i;

  if (options_.on_shear_start) {
    Packing now;
    for (std::size_t i = 0; i < p.size(); ++i) now.spheres.push_back({p.position(i), p.radius[i]});
    const auto& bx = sim.walls();
    auto coord = [&](std::size_t w, int d) {
      const Vec3& q = std::get<PlaneGeometry>(bx[w].geometry).point;
      return d == 0 ? q.x : (d == 1 ? q.y : q.z);
    };
    if (spec_.shape == SpecimenShape::box)
      now.walls = std::array<double, 6>{coord(BoxCell::kXMin, 0), coord(BoxCell::kXMax, 0), coord(BoxCell::kYMin, 1),
                                        coord(BoxCell::kYMax, 1), coord(kBottomPlaten, 2), coord(kTopPlaten, 2)};
    options_.on_shear_start(now);
  }
  sim.walls()[kTopPlaten].velocity = {0.0, 0.0, -spec_.axial_strain_rate * h0};
  const double dt = sim.settings().time_step;
  const auto total = static_cast<std::uint64_t>(std::ceil(spec_.final_axial_strain / (spec_.axial_strain_rate * dt)));
  const std::uint64_t every = std::max<std::uint64_t>(1, total / static_cast<std::uint64_t>(spec_.output_rows));
  const double time0 = sim.time();
  result_.rows.push_back(sample(h0, v0, gauge, time0));
  last_report_ = -1;
  const auto shear_t0 = std::chrono::steady_clock::now();
  for (std::uint64_t s = 1; s <= total; ++s) {
    step();
    if (s % every == 0 || s == total) {
      result_.rows.push_back(sample(h0, v0, gauge, time0));
      const ShearRow& r = result_.rows.back();
      check_cancelled();
      report("shear", static_cast<double>(s) / static_cast<double>(total), r.axial_strain, r.deviator_kPa);
    }
  }
  result_.shear_steps = total;
  for (const auto& w : sim.walls()) result_.wall_names.push_back(w.name);
  if (const auto* cyl = dynamic_cast<const CylinderCell*>(cell_.get()))
    for (int k = 0; k < cyl->rings(); ++k) result_.final_ring_radii.push_back(CylinderCell::ring_radius(sim, k));
  const double secs = std::chrono::duration<double>(std::chrono::steady_clock::now() - shear_t0).count();
  result_.shear_particle_steps_per_s = static_cast<double>(p.size()) * static_cast<double>(total) / secs;
}

std::unique_ptr<TriaxialCell> TestRun::make_cell(const Packing* packing) const {
  if (spec_.shape == SpecimenShape::cylinder)
    return std::make_unique<CylinderCell>(0.5 * spec_.diameter, spec_.height, spec_.lateral_rings);
  if (packing && packing->walls) {
    const auto& w = *packing->walls;
    return std::make_unique<BoxCell>(w[1] - w[0], w[3] - w[2], w[5] - w[4], w[0], w[2], w[4]);
  }
  return std::make_unique<BoxCell>(spec_.diameter, spec_.diameter, spec_.height, -0.5 * spec_.diameter,
                                   -0.5 * spec_.diameter, 0.0);
}

void TestRun::build(Particles particles, const Packing* packing) {
  cell_ = make_cell(packing);
  const double wall_e = spec_.material.young_modulus * spec_.wall_stiffness_ratio;
  const WallMaterial platens{wall_e, spec_.wall_poisson_ratio, spec_.platen_friction, 0.0};
  const WallMaterial lateral{wall_e, spec_.wall_poisson_ratio, spec_.lateral_friction, 0.0};
  double d_min = INFINITY;
  for (double r : particles.radius) d_min = std::min(d_min, 2.0 * r / size_ratio_);
  SimulationSettings set;
  const double r_min = 0.5 * d_min;
  set.time_step = run_time_step(spec_, r_min);
  set.skin = spec_.skin_fraction * r_min;
  set.threads = spec_.threads;
  set.local_damping = spec_.preparation_damping;
  set.gravity = {0.0, 0.0, -spec_.gravity};
  set.servo = spec_.servo;
  result_.time_step = set.time_step;
  ParticleMaterial prep = spec_.material;
  prep.sliding_friction = preparation_friction_;
  prep.friction_damage = 0.0;  // no asperity wear before shear (shear())
  sim_ = std::make_unique<Simulation>(std::move(particles), particle_pair_coefficients(prep),
                                      cell_->make_walls(spec_.material, platens, lateral), set);
  wall_friction_in_shear_.clear();
  for (const auto& w : sim_->walls()) wall_friction_in_shear_.push_back(w.coefficients.friction);
}

Packing TestRun::prepare() {
  validate_psd(spec_.psd);
  GeneratedSpecimen specimen = generate_specimen(spec_);
  size_ratio_ = specimen.initial_size_ratio;
  build(std::move(specimen.particles), nullptr);
  grow();
  growth_timers_ = sim_->timers();
  size_ratio_ = 1.0;
  Packing out;
  const Particles& p = sim_->particles();
  for (std::size_t i = 0; i < p.size(); ++i) out.spheres.push_back({p.position(i), p.radius[i]});
  if (const auto* box = dynamic_cast<const BoxCell*>(cell_.get())) {
    (void)box;
    out.walls = std::array<double, 6>{-0.5 * spec_.diameter, 0.5 * spec_.diameter, -0.5 * spec_.diameter,
                                      0.5 * spec_.diameter, 0.0, spec_.height};
  }
  if (spec_.porosity_tolerance > 0.0) out.preparation_friction = preparation_friction_;
  return out;
}

double TestRun::porosity_now() const { return 1.0 - solid_volume(sim_->particles()) / cell_->volume(*sim_); }

// The preparation friction that gives specimen.porosity at the start of
// shear within specimen.porosity_tolerance (docs/design.md section 4, step
// 3): radius expansion and the first consolidation pass at a lower friction
// pack denser. The bracket is [0, the particles' own sliding friction]
// (widened to the given preparation friction if that is higher): 0 gives
// the densest packing the method makes, the material's friction the
// loosest its spheres hold. Each trial is a whole preparation (growth and
// both consolidation passes); false position with the Illinois correction
// narrows the bracket.
Packing TestRun::prepare_to_porosity() {
  const double target = spec_.porosity, tolerance = spec_.porosity_tolerance;
  struct Trial {
    double friction, porosity;
    Packing grown;
  };
  auto trial = [&](double friction) {
    preparation_friction_ = friction;
    Trial t{friction, 0.0, prepare()};
    load(t.grown);
    consolidate_twice();
    t.porosity = porosity_now();
    search_steps_ += static_cast<std::uint64_t>(spec_.growth_steps) + sim_->steps_done();
    result_.porosity_trials.emplace_back(friction, t.porosity);
    return t;
  };
  auto accept = [&](Trial& t) {
    // run() counts the accepted packing's growth as its own; its
    // consolidation is run again there from the packing at rest (the
    // state a cached packing starts from), so this trial's stays counted.
    search_steps_ -= static_cast<std::uint64_t>(spec_.growth_steps);
    preparation_friction_ = t.friction;
    return std::move(t.grown);
  };
  auto within = [&](const Trial& t) { return std::abs(t.porosity - target) <= tolerance; };
  auto trials_text = [&] {
    std::string s;
    for (const auto& [mu, n] : result_.porosity_trials) s += fmt::format(" {:.4f}@{:.3g}", n, mu);
    return s;
  };

  Trial first = trial(spec_.preparation_friction);
  if (within(first)) return accept(first);
  const double loosest = std::max(spec_.material.sliding_friction, spec_.preparation_friction);
  const bool too_loose = first.porosity > target;
  Trial end = trial(too_loose ? 0.0 : loosest);
  if (within(end)) return accept(end);
  if (too_loose ? end.porosity > target : end.porosity < target)
    throw SimulationError(fmt::format(
        "specimen.porosity = {:.4f} at the start of shear is out of reach: the {} packing these spheres make "
        "(preparation friction {:g}) has porosity {:.4f} (porosity@friction tried:{})",
        target, too_loose ? "densest" : "loosest", end.friction, end.porosity, trials_text()));
  Trial lo = too_loose ? std::move(end) : std::move(first);   // the denser end
  Trial hi = too_loose ? std::move(first) : std::move(end);   // the looser end
  int kept_lo = 0, kept_hi = 0;  // Illinois: halve the weight of an end kept twice
  for (int k = 2; k < kMaxPorosityTrials; ++k) {
    const double wl = kept_lo >= 2 ? 0.5 : 1.0, wh = kept_hi >= 2 ? 0.5 : 1.0;
    const double dl = (target - lo.porosity) * wl, dh = (hi.porosity - target) * wh;
    const double friction = lo.friction + (hi.friction - lo.friction) * dl / (dl + dh);
    Trial t = trial(friction);
    if (within(t)) return accept(t);
    if (t.porosity < target) {
      lo = std::move(t);
      kept_lo = 0;
      ++kept_hi;
    } else {
      hi = std::move(t);
      kept_hi = 0;
      ++kept_lo;
    }
  }
  throw SimulationError(fmt::format(
      "specimen.porosity = {:.4f} at the start of shear not reached within {:g} in {} preparations "
      "(porosity@friction tried:{})",
      target, tolerance, kMaxPorosityTrials, trials_text()));
}

void TestRun::load(const Packing& start) {
  Particles particles;
  std::vector<double> d;
  for (const auto& sp : start.spheres) {
    particles.add(sp.centre, sp.radius, spec_.material.density);
    d.push_back(2.0 * sp.radius);
  }
  if (d.empty()) throw InputError("the packing holds no particles");
  const bool generated = options_.initial_packing == nullptr;
  result_.particles = particles.size();
  result_.d50 = mass_median_diameter(d);
  result_.d_min = *std::min_element(d.begin(), d.end());
  result_.d_max = *std::max_element(d.begin(), d.end());
  result_.scale_factor = generated || !spec_.psd.empty() ? specimen_scale_factor(spec_) : 1.0;
  build(std::move(particles), &start);
  const double side = spec_.shape == SpecimenShape::box && start.walls
                          ? std::min((*start.walls)[1] - (*start.walls)[0], (*start.walls)[3] - (*start.walls)[2])
                          : spec_.diameter;
  result_.specimen_to_d50 = side / result_.d50;
  result_.porosity_prepared = porosity_now();
}

void TestRun::consolidate_twice() {
  // Both passes without the wall friction that could hold a fixed wall off
  // sigma3 (TriaxialCell::friction_locking_walls): the first at the
  // preparation friction, the second at the particles' own friction, which
  // the packing settles to at sigma3. Wall friction comes back at the start
  // of shear (shear()): switched on at rest, it changes no force, so every
  // wall starts shear balanced. Restored between the passes instead, it let
  // a fixed box wall sit off sigma3 by whatever the rough platens carried
  // (1.3 % at platen friction 0.62, 1 696 spheres, H/D = 1: never within the
  // 1 % tolerance), and such runs failed for the end-restraint re-calibration.
  for (std::size_t w : cell_->friction_locking_walls()) sim_->walls()[w].coefficients.friction = 0.0;
  consolidate("consolidation");
  sim_->particle_contact().friction = spec_.material.sliding_friction;
  consolidate("consolidation");
}

TriaxialResult TestRun::run() {
  const auto t0 = std::chrono::steady_clock::now();
  validate(spec_.material);
  if (options_.vtk_every > 0) std::filesystem::create_directories(options_.vtk_dir);
  const bool generated = options_.initial_packing == nullptr;
  grown_here_ = generated || options_.from_cache;
  if (!generated && spec_.shape == SpecimenShape::box && !options_.initial_packing->walls)
    throw InputError("the packing has no `# walls xmin xmax ymin ymax zmin zmax` header");
  Packing grown;
  if (generated) {
    grown = spec_.porosity_tolerance > 0.0 ? prepare_to_porosity() : prepare();
    if (options_.on_prepared) options_.on_prepared(grown);
  }
  // Every run, fresh or from a stored packing, starts from the packing at
  // rest in a new simulation: so a cached packing gives the same numbers.
  const Packing& start = generated ? grown : *options_.initial_packing;
  if (start.preparation_friction) preparation_friction_ = *start.preparation_friction;
  load(start);
  if (result_.specimen_to_d50 < 5.0)
    result_.warnings.push_back(fmt::format(
        "D/d50 = {:.1f} is below 5: the specimen is too few particles across to be representative",
        result_.specimen_to_d50));
  if (spec_.shape == SpecimenShape::box && spec_.lateral_rings > 1)
    result_.warnings.push_back(fmt::format(
        "boundary.lateral_rings = {} has no effect on a box specimen: its lateral boundary is four rigid "
        "walls (rings are the cylinder's)",
        spec_.lateral_rings));
  if (spec_.material.corner_strength > 0.0 &&
      (spec_.material.rolling_model == RollingModel::none || !(spec_.material.rolling_friction > 0.0)))
    result_.warnings.push_back(
        "material.corner_strength_MPa has no effect without rolling resistance: corner breakage weakens the "
        "rolling limit (set material.rolling_model and material.rolling_friction)");

  if (generated || options_.consolidate) consolidate_twice();
  sim_->particle_contact().friction = spec_.material.sliding_friction;
  result_.porosity_target = spec_.porosity;
  result_.porosity_consolidated = porosity_now();
  result_.coordination_consolidated = sim_->coordination_number();
  result_.preparation_friction = preparation_friction_;
  result_.preparation_steps = sim_->steps_done() + (options_.initial_packing && !options_.from_cache ? 0 : static_cast<std::uint64_t>(spec_.growth_steps)) + search_steps_;
  if (stop_at_shear_start_) {
    result_.wall_seconds = std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
    return result_;
  }

  shear();

  for (const auto& r : result_.rows) result_.inertial_number_max = std::max(result_.inertial_number_max, r.inertial_number);
  if (result_.inertial_number_max > kQuasiStaticInertialNumber)
    result_.warnings.push_back(fmt::format(
        "maximum inertial number {:.2e} exceeds {:.0e}: the shear is not quasi-static; lower "
        "test.axial_strain_rate_per_s",
        result_.inertial_number_max, kQuasiStaticInertialNumber));

  TestCurve& c = result_.curve;
  c.confining_pressure_kPa = spec_.confining_pressure / 1e3;
  const bool middle = spec_.measurement == StrainMeasurement::middle_layers;
  c.measurement = middle ? "middle_layers" : "global";
  for (const auto& r : result_.rows) {
    c.axial_strain.push_back(middle ? r.middle_axial_strain : r.axial_strain);
    c.deviator_stress_kPa.push_back(r.deviator_kPa);
    c.volumetric_strain.push_back(middle ? r.middle_volumetric_strain : r.volumetric_strain);
    c.radial_strain.push_back(middle ? r.middle_radial_strain : r.radial_strain);
  }
  result_.wall_seconds = std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
  for (int k = 0; k < static_cast<int>(Stage::count); ++k)
    result_.stage_seconds.emplace_back(std::string(kStageNames[static_cast<std::size_t>(k)]),
                                       sim_->timers().seconds(static_cast<Stage>(k)) + growth_timers_.seconds(static_cast<Stage>(k)));
  return result_;
}

}  // namespace

TriaxialResult run_triaxial_test(const TriaxialSpec& spec, const TriaxialOptions& options) {
  TestRun run(spec, options);
  return run.run();
}

Packing prepare_packing(const TriaxialSpec& spec, const TriaxialOptions& options) {
  Packing out;
  TriaxialOptions o = options;
  o.on_prepared = [&](const Packing& p) { out = p; throw PreparedOnly(); };
  try {
    TestRun run(spec, o);
    run.run();
  } catch (const PreparedOnly&) {
  }
  return out;
}

TriaxialResult consolidated_state(const TriaxialSpec& spec, const TriaxialOptions& options) {
  TestRun run(spec, options, true);
  return run.run();
}

}  // namespace triaxcal::engine
