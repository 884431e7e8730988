// The diagnosis driver: runs the calibrations and the DEM probes, measures
// what the decision needs and hands it to decision_rules.hpp (diagnose.hpp
// has the method).
#include "study/diagnosis/diagnose.hpp"
#include "study/diagnosis/failed_runs_summary.hpp"
#include "study/diagnosis/linearised_start.hpp"

#include <algorithm>
#include <cmath>
#include <fmt/core.h>
#include <limits>
#include <map>
#include <set>

#include <Eigen/Dense>

#include "engine/core/errors.hpp"
#include "study/analysis/bounds.hpp"
#include "study/calibration/bound_extension.hpp"
#include "study/calibration/db_evaluator.hpp"
#include "study/calibration/run_cost.hpp"
#include "study/diagnosis/catalog.hpp"

namespace triaxcal::study::diagnosis {
namespace {
using calibration::CalibrationSpec;
using calibration::Evaluation;
using calibration::TestRun;
constexpr double kNaN = std::numeric_limits<double>::quiet_NaN();
constexpr double kNoLimit = std::numeric_limits<double>::infinity();

// The misfit's view of one test as a vector: q/sigma3 over the recorded
// peak and eps_v over the recorded range on the strain grid, each weighted
// as in the misfit (calibration/misfit.cpp).
std::vector<double> normalised(const engine::TestCurve& c, const calibration::Target& t, const CalibrationSpec& s,
                               const std::vector<double>& grid) {
  const auto& rec = *t.curve;
  const double s3 = t.confining_pressure_kPa;
  const double q_scale = std::max(*std::max_element(rec.deviator_stress_kPa.begin(), rec.deviator_stress_kPa.end()) / s3, 1e-6);
  const auto [vmin, vmax] = std::minmax_element(rec.volumetric_strain.begin(), rec.volumetric_strain.end());
  const double v_scale = std::max(*vmax - *vmin, 1e-3);
  const double wq = std::sqrt(s.weights.q), wv = std::sqrt(s.weights.volumetric);
  std::vector<double> v;
  for (double e : grid) v.push_back(wq * calibration::interpolate(c.axial_strain, c.deviator_stress_kPa, e) / s3 / q_scale);
  for (double e : grid) v.push_back(wv * calibration::interpolate(c.axial_strain, c.volumetric_strain, e) / v_scale);
  return v;
}

const TestRun* run_of(const std::vector<TestRun>& runs, int target, std::optional<std::uint64_t> seed = std::nullopt) {
  for (const auto& r : runs)
    if (r.target == target && r.ok && (!seed || r.seed == *seed)) return &r;
  return nullptr;
}

// The base spec extended by a candidate: its settings on, its parameters free.
CalibrationSpec with_candidate(const CalibrationSpec& base, const Candidate& c) {
  CalibrationSpec s = base;
  for (const auto& [k, v] : c.set_choices) s.set_choices[k] = v;
  for (const auto& [k, v] : c.set_values) s.set_values[k] = v;
  for (const auto& p : c.parameters) s.free.push_back({p.key, p.lower, p.upper, p.log_scale});
  return s;
}

std::string cell_name(const MismatchCell& c) {
  return fmt::format("{} {} at {:g} kPa", c.curve, c.range, c.confining_pressure_kPa);
}

double mean_of(const std::vector<double>& v) {
  double m = 0.0;
  for (double x : v) m += x;
  return v.empty() ? kNaN : m / static_cast<double>(v.size());
}

class Driver {
 public:
  Driver(const Design& d, const CalibrationSpec& base, const DiagnosisSpec& spec, results_db::ResultsDb& db,
         Executor& ex, const DiagnoseOptions& o)
      : d_(d), base_(base), spec_(spec), db_(db), ex_(ex), o_(o), resumed_(db, d.name) {
    // The replicate packings are the yardstick (the packing quantile) and
    // the unbiased judges of every model (diagnose.hpp, step 3).
    base_.replicate_seeds = std::max(base_.replicate_seeds, spec_.replicate_seeds);
    // Bounds are blamed before physics: the base calibration widens a bound
    // its answer sits on whatever the design says (diagnose.hpp, step 2).
    if (!base_.extend_bounds)
      r_.notes.push_back("[calibration] extend_bounds = false is overridden: the diagnosis widens a bound the base "
                         "answer sits on before it blames missing physics");
    base_.extend_bounds = true;
    for (std::size_t i = 0; i < base_.targets.size(); ++i)
      if (!base_.targets[i].held_out) fitted_.push_back(static_cast<int>(i));
    for (int t : fitted_)
      if (!base_.targets[static_cast<std::size_t>(t)].curve)
        throw engine::InputError(d.path + ": diagnosis needs recorded curves ([calibration] recordings), not targets");
    for (int t : fitted_)
      grids_.push_back(calibration::strain_grid(base_.targets[static_cast<std::size_t>(t)], d.base.final_axial_strain,
                                                base_.grid_points));
    for (int i = 0; i < base_.replicate_seeds; ++i)
      replicate_seeds_.push_back(d_.seeds.back() + 1000 + static_cast<std::uint64_t>(i));
    r_.rules = spec_.rules;
    r_.replicate_seeds = base_.replicate_seeds;
    r_.independent_cells = 10 * static_cast<int>(fitted_.size());
    resolve_material_class();
  }

  DiagnosisResult run() {
    if (resumed_.later_runs() > 0)
      log(fmt::format("{} run(s) stored since this diagnosis first began ({}): each counts once asked for again, so "
                      "this attempt takes the first one's path",
                      resumed_.later_runs(), resumed_.first_attempt_started()));
    log("== base calibration");
    {
      calibration::DbEvaluator ev(d_, base_, db_, ex_, o_.runner, d_.name, &resumed_);
      r_.base = calibration::calibrate(base_, d_.seeds, ev, calibrate_options(base_));
    }
    r_.runs_used += r_.base.runs_used;
    r_.rmse_before = r_.rmse_after = r_.base.best_misfit;
    r_.replicate_scatter = r_.base.replicate_scatter;
    DecisionInput in;
    if (r_.base.best.empty()) {
      in.base_available = false;
      return finish(in);
    }
    in.bounds_unresolved = widen_base_bounds();
    base_.free = r_.base.free;  // as widened: the coded directions and the candidates start from them
    r_.base_on_bound = calibration::keys_on_bound(r_.base.free, r_.base.best);
    r_.base_beyond_physical_range = calibration::beyond_physical_range(r_.base);
    in.base_held_beyond_physical_range = held_beyond(r_.base_beyond_physical_range);
    r_.mismatch = map_of(r_.base, true);
    for (const auto& c : r_.mismatch.cells)
      if (c.significant) in.base_significant_cells.push_back(cell_name(c));
    r_.base_judged = judged_misfits(r_.base);
    if (!r_.base_judged.empty()) r_.rmse_before = r_.rmse_after = mean_of(r_.base_judged);
    r_.packing_quantile = packing_quantile();
    in.base_misfit = r_.rmse_before;
    in.packing_quantile = r_.packing_quantile;
    if (!in.bounds_unresolved.empty() || !std::isfinite(in.packing_quantile) || in.base_misfit <= in.packing_quantile) {
      for (const auto& name : spec_.candidates) {
        RankedCandidate rc;
        rc.name = name;
        rc.status = "not_examined";
        rc.evidence = "not examined: the answer was settled before any candidate (conclusion)";
        r_.ranking.push_back(rc);
      }
      return finish(in);
    }
    {
      calibration::DbEvaluator ev(d_, base_, db_, ex_, o_.runner, d_.name, &resumed_);
      signatures(ev);
    }
    model(in);
    return finish(in);
  }

 private:
  void log(const std::string& s) const {
    if (o_.log) o_.log(s);
  }
  bool cancelled() const { return o_.cancelled && o_.cancelled(); }
  calibration::CalibrateOptions calibrate_options(const CalibrationSpec& s) const {
    calibration::CalibrateOptions c;
    c.cancelled = o_.cancelled;
    c.log = o_.log;
    c.final_axial_strain = d_.base.final_axial_strain;
    c.run_particle_steps = calibration::run_particle_steps_model(d_, s);
    return c;
  }
  int budget_left() const { return spec_.budget_runs - r_.runs_used; }
  // The fewest runs a calibration of `free_count` parameters is given:
  // (fitted tests x seeds) x (2 x free + 3), a space-filling design and a
  // first fit (calibrate.cpp).
  int least_calibration_runs(std::size_t free_count) const {
    return static_cast<int>(fitted_.size() * d_.seeds.size()) * (2 * static_cast<int>(free_count) + 3);
  }

  // The design's class, else the recordings' `# material_class:` header
  // (all that give one must agree), else unknown.
  void resolve_material_class() {
    if (spec_.material_class) {
      r_.material_class = *spec_.material_class;
      r_.material_class_source = "design";
      return;
    }
    r_.material_class_source = "not declared";
    if (const auto c = material_class_of_recordings(base_.targets, fitted_)) {
      r_.material_class = *c;
      r_.material_class_source = "recordings";
    }
  }

  // Bounds first (diagnose.hpp, step 2). The base calibration widens a
  // bound its answer sits on while its own budget lasts; a bound it could
  // still widen (not at its physical limit) when that budget ended is
  // widened here and the base re-calibrated from the diagnosis budget.
  // Returns why a widenable bound stays unresolved (empty when none does).
  std::string widen_base_bounds() {
    std::vector<std::pair<std::size_t, analysis::BoundSide>> widenable;
    const auto coded = calibration::to_coded(r_.base.free, r_.base.best);
    for (std::size_t i = 0; i < r_.base.free.size(); ++i) {
      const auto side = analysis::bound_side(coded[i]);
      if (side == analysis::BoundSide::none) continue;
      calibration::FreeParameter probe = r_.base.free[i];
      if (calibration::extend_bound(probe, side)) widenable.push_back({i, side});
      else
        r_.notes.push_back(fmt::format("{} is on its bound at the limit the parameter may reach: the bound is the "
                                       "material's, not a search bound to blame",
                                       r_.base.free[i].key));
    }
    if (widenable.empty()) return {};
    std::string keys;
    for (const auto& [i, side] : widenable) keys += (keys.empty() ? "" : ", ") + r_.base.free[i].key;
    // What the signatures will cost is kept back, so the candidates can
    // still be probed; the re-calibration gets an equal share beside the
    // leading candidates.
    const int probes = static_cast<int>(fitted_.size() * (r_.base.free.size() + spec_.candidates.size()));
    const int spare = budget_left() - probes;
    const int least = least_calibration_runs(r_.base.free.size());
    if (spare < least)
      return fmt::format("{} on a bound, and the diagnosis budget ({} runs left, {} kept for the probes) cannot pay for "
                         "a re-calibration with the bound widened ({} runs at least); raise [diagnosis] budget_runs",
                         keys, budget_left(), probes, least);
    CalibrationSpec widened = base_;
    widened.free = r_.base.free;
    for (const auto& [i, side] : widenable)
      if (auto ext = calibration::extend_bound(widened.free[i], side)) r_.base_bound_extensions.push_back(*ext);
    widened.budget_runs = std::max(least, spare / (spec_.leading + 1));
    widened.budget_particle_steps.reset();  // the diagnosis budget is in runs
    log(fmt::format("== base re-calibration with {} widened ({} runs at most)", keys, widened.budget_runs));
    calibration::DbEvaluator ev(d_, widened, db_, ex_, o_.runner, d_.name, &resumed_);
    auto copts = calibrate_options(widened);
    copts.start = r_.base.best;
    copts.initial_points = {r_.base.best};
    auto res = calibration::calibrate(widened, d_.seeds, ev, copts);
    r_.runs_used += res.runs_used;
    if (res.best.empty()) return fmt::format("{} on a bound, and the re-calibration with it widened found no answer", keys);
    r_.notes.push_back(fmt::format("the base answer had {} on a bound: widened and re-calibrated before any candidate "
                                   "(verified misfit {:.4f} -> {:.4f})",
                                   keys, r_.base.best_misfit, res.best_misfit));
    r_.base = std::move(res);
    r_.rmse_before = r_.rmse_after = r_.base.best_misfit;
    r_.replicate_scatter = r_.base.replicate_scatter;
    // Still on a bound it could widen: the budget ended first.
    const auto again = calibration::to_coded(r_.base.free, r_.base.best);
    std::string still;
    for (std::size_t i = 0; i < r_.base.free.size(); ++i) {
      calibration::FreeParameter probe = r_.base.free[i];
      if (calibration::extend_bound(probe, analysis::bound_side(again[i])))
        still += (still.empty() ? "" : ", ") + r_.base.free[i].key;
    }
    return still.empty() ? std::string()
                         : fmt::format("{} still on a bound after the re-calibration, and the budget ended before it "
                                       "could be widened further; raise [diagnosis] budget_runs",
                                       still);
  }

  // The overall misfit of a calibration's answer against the recordings at
  // each replicate seed, in seed order (the "replicate" evaluation):
  // packings the search never saw, so unbiased where the best verified
  // misfit is the luckiest of many.
  std::vector<double> judged_misfits(const calibration::CalibrationResult& c) const {
    std::vector<double> out;
    for (const auto& e : c.history) {
      if (e.origin != "replicate") continue;
      std::map<std::uint64_t, std::vector<calibration::TestMisfit>> by_seed;
      for (const auto& run : e.runs)
        if (run.ok) by_seed[run.seed].push_back(run.misfit);
      for (const auto& [seed, tests] : by_seed)
        if (tests.size() == fitted_.size()) out.push_back(calibration::overall_misfit(tests));
    }
    return out;
  }

  // Every run of the answer: the verification runs (design seeds) and the
  // replicate runs, one packing per seed.
  static std::vector<TestRun> answer_runs(const calibration::CalibrationResult& c) {
    std::vector<TestRun> runs = c.best_runs;
    for (const auto& e : c.history)
      if (e.origin == "replicate") runs.insert(runs.end(), e.runs.begin(), e.runs.end());
    return runs;
  }

  // The packing quantile Q (decision_rules.hpp) from the misfits between
  // every pair of packings of the base answer (its seeds and the replicate
  // seeds), scored as the misfit scores a recording: s = their RMS.
  double packing_quantile() {
    const auto runs = answer_runs(r_.base);
    std::set<std::uint64_t> seeds;
    for (const auto& r : runs) seeds.insert(r.seed);
    const std::vector<std::uint64_t> order(seeds.begin(), seeds.end());
    double sum = 0.0;
    int pairs = 0;
    for (std::size_t a = 0; a < order.size(); ++a)
      for (std::size_t b = a + 1; b < order.size(); ++b) {
        std::vector<calibration::TestMisfit> tests;
        for (int t : fitted_) {
          const auto* ra = run_of(runs, t, order[a]);
          const auto* rb = run_of(runs, t, order[b]);
          if (!ra || !rb) break;
          calibration::Target as_target = base_.targets[static_cast<std::size_t>(t)];
          as_target.curve = rb->curve;
          as_target.responses = rb->responses;
          tests.push_back(calibration::test_misfit(ra->curve, ra->responses, as_target, base_));
        }
        if (tests.size() != fitted_.size()) continue;
        const double m = calibration::overall_misfit(tests);
        r_.packing_misfits.push_back(m);
        sum += m * m;
        ++pairs;
      }
    if (pairs == 0) return kNaN;
    r_.packing_scatter = std::sqrt(sum / pairs);
    return packing_misfit_quantile(r_.packing_scatter, r_.independent_cells, spec_.rules.packing_quantile);
  }

  // The mismatch map of an answer: every packing of it against the
  // recordings; with `keep_curves`, the base curves for the report.
  MismatchMap map_of(const calibration::CalibrationResult& c, bool keep_curves) {
    const auto runs = answer_runs(c);
    std::vector<MismatchInput> in;
    for (int t : fitted_) {
      const auto* best = run_of(c.best_runs, t);
      if (best == nullptr) continue;
      MismatchInput m;
      m.confining_pressure_kPa = base_.targets[static_cast<std::size_t>(t)].confining_pressure_kPa;
      m.recorded = *base_.targets[static_cast<std::size_t>(t)].curve;
      m.simulated.push_back(best->curve);
      for (const auto& r : runs)
        if (r.target == t && r.ok && r.seed != best->seed) m.simulated.push_back(r.curve);
      in.push_back(m);
      if (keep_curves) {
        DiagnosisResult::TestCurves tc;
        tc.confining_pressure_kPa = m.confining_pressure_kPa;
        tc.recorded = m.recorded;
        tc.before = best->curve;
        r_.curves.push_back(tc);
      }
    }
    try {
      return mismatch_map(in);
    } catch (const std::exception& e) {
      r_.notes.push_back(std::string("mismatch map: ") + e.what());
      return {};
    }
  }

  // The stacked normalised vector of an evaluation's runs (empty when a run failed).
  std::vector<double> vector_of(const std::vector<TestRun>& runs, const CalibrationSpec& s) const {
    std::vector<double> v;
    for (std::size_t i = 0; i < fitted_.size(); ++i) {
      const auto* r = run_of(runs, fitted_[i]);
      if (r == nullptr) return {};
      const auto part = normalised(r->curve, s.targets[static_cast<std::size_t>(fitted_[i])], s, grids_[i]);
      v.insert(v.end(), part.begin(), part.end());
    }
    return v;
  }

  void signatures(calibration::DbEvaluator& ev0) {
    log("== signatures at the base answer");
    const std::vector<std::uint64_t> seed{d_.seeds.front()};
    std::vector<double> recorded;
    for (std::size_t i = 0; i < fitted_.size(); ++i) {
      const auto& t = base_.targets[static_cast<std::size_t>(fitted_[i])];
      const auto part = normalised(*t.curve, t, base_, grids_[i]);
      recorded.insert(recorded.end(), part.begin(), part.end());
    }
    const auto base_vec = vector_of(r_.base.best_runs, base_);
    if (base_vec.empty()) {
      r_.notes.push_back("the base answer's runs are incomplete: no signatures");
      return;
    }
    const Eigen::Index n = static_cast<Eigen::Index>(base_vec.size());
    const auto as_eigen = [&](const std::vector<double>& v) {
      return Eigen::Map<const Eigen::VectorXd>(v.data(), static_cast<Eigen::Index>(v.size())).eval();
    };
    const Eigen::VectorXd b = as_eigen(base_vec);
    const Eigen::VectorXd residual = as_eigen(recorded) - b;

    // The directions the base parameters can absorb.
    const int k = static_cast<int>(base_.free.size());
    Eigen::MatrixXd J(n, 0);
    std::vector<int> direction_index;
    std::vector<double> direction_step;
    const auto x0c = calibration::to_coded(base_.free, r_.base.best);
    const int per_probe = static_cast<int>(fitted_.size());
    for (int i = 0; i < k && !cancelled(); ++i) {
      if (budget_left() < per_probe) {
        r_.budget_exhausted = true;
        r_.notes.push_back("the budget ran out during the base-direction runs");
        break;
      }
      auto xc = x0c;
      const double step = xc[static_cast<std::size_t>(i)] > 0.5 ? -0.3 : 0.3;
      xc[static_cast<std::size_t>(i)] += step;
      const auto e = ev0.evaluate({calibration::from_coded(base_.free, xc)}, fitted_, seed, "direction", calibration::Fidelity::high).front();
      r_.runs_used += e.new_runs;
      const auto v = vector_of(e.runs, base_);
      if (v.empty()) {
        r_.notes.push_back("a base-direction run failed: " + base_.free[static_cast<std::size_t>(i)].key + " left out");
        continue;
      }
      J.conservativeResize(n, J.cols() + 1);
      J.col(J.cols() - 1) = as_eigen(v) - b;
      direction_index.push_back(i);
      direction_step.push_back(step);
    }
    linearisation_.directions = J;
    linearisation_.direction_index = direction_index;
    linearisation_.direction_step = direction_step;
    linearisation_.recorded = as_eigen(recorded);
    Eigen::MatrixXd Q(n, 0);
    if (J.cols() > 0) {
      Eigen::HouseholderQR<Eigen::MatrixXd> qr(J);
      Q = qr.householderQ() * Eigen::MatrixXd::Identity(n, J.cols());
    }
    const auto project = [&](const Eigen::VectorXd& v) -> Eigen::VectorXd {
      return Q.cols() > 0 ? (v - Q * (Q.transpose() * v)).eval() : v;
    };
    const Eigen::VectorXd pr = project(residual);
    const double pr2 = pr.squaredNorm();
    const double absorbed = residual.squaredNorm() > 0 ? 1.0 - pr2 / residual.squaredNorm() : 0.0;
    r_.notes.push_back(fmt::format("the base parameters' directions absorb {:.0f} % of the residual at the answer",
                                   100.0 * absorbed));

    const std::string measurement = base_.targets[static_cast<std::size_t>(fitted_.front())].header.count("measurement")
                                        ? base_.targets[static_cast<std::size_t>(fitted_.front())].header.at("measurement")
                                        : "global";
    for (const auto& name : spec_.candidates) {
      const Candidate& c = *find_candidate(name);
      RankedCandidate rc;
      rc.name = name;
      rc.not_applicable = not_applicable_reason(c, d_.base, measurement);
      for (const auto& p : c.parameters)
        if (std::any_of(base_.free.begin(), base_.free.end(), [&](const auto& f) { return f.key == p.key; }))
          rc.not_applicable = p.key + " is already a free parameter of the base calibration";
      if (!rc.not_applicable.empty()) {
        rc.evidence = "not applicable: " + rc.not_applicable;
        rc.status = "not_applicable";
        r_.ranking.push_back(rc);
        continue;
      }
      if (cancelled()) break;
      if (budget_left() < per_probe) {
        r_.budget_exhausted = true;
        rc.evidence = "not probed: the diagnosis budget ran out";
        rc.status = "untested";
        rc.untested = "the budget ran out before its probe";
        r_.ranking.push_back(rc);
        continue;
      }
      const CalibrationSpec sc = with_candidate(base_, c);
      calibration::DbEvaluator ev(d_, sc, db_, ex_, o_.runner, d_.name, &resumed_);
      std::vector<double> x = r_.base.best;
      for (const auto& p : c.parameters) x.push_back(p.probe_value);
      const auto e = ev.evaluate({x}, fitted_, seed, "probe " + name, calibration::Fidelity::high).front();
      r_.runs_used += e.new_runs;
      const auto v = vector_of(e.runs, sc);
      if (v.empty()) {
        rc.evidence = "the probe run failed: no signature";
        rc.status = "untested";
        rc.untested = "its probe run failed";
        r_.ranking.push_back(rc);
        continue;
      }
      const Eigen::VectorXd sig = as_eigen(v) - b;
      const Eigen::VectorXd ps = project(sig);
      const double dot = ps.dot(pr), ps2 = ps.squaredNorm();
      rc.score = dot > 0.0 && ps2 > 0.0 && pr2 > 0.0 ? dot * dot / (ps2 * pr2) : 0.0;
      const double amplitude = ps2 > 0.0 ? dot / ps2 : 0.0;
      // Where the matched part is largest: the curve/pressure pieces holding
      // the majority of the signature's projected energy (rule b).
      std::vector<std::pair<CurvePiece, double>> energy;
      const Eigen::Index g = static_cast<Eigen::Index>(grids_.front().size());
      for (std::size_t i = 0; i < fitted_.size(); ++i)
        for (int curve = 0; curve < 2; ++curve)
          energy.push_back({CurvePiece{curve == 0 ? kCurveQ : kCurveVolumetric,
                                       base_.targets[static_cast<std::size_t>(fitted_[i])].confining_pressure_kPa},
                            ps.segment(static_cast<Eigen::Index>(i) * 2 * g + curve * g, g).squaredNorm()});
      rc.signature_where = where_largest(energy, spec_.rules.signature_share);
      rc.signature_energy = energy;
      std::string where;
      for (const auto& piece : rc.signature_where)
        where += fmt::format("{}{} at {:g} kPa", where.empty() ? "" : ", ", piece.curve, piece.confining_pressure_kPa);
      std::string probe;
      for (const auto& p : c.parameters) probe += fmt::format("{}{} = {:g}", probe.empty() ? "" : ", ", p.key, p.probe_value);
      rc.evidence = fmt::format(
          "its signature ({}) explains {:.0f} % of the mismatch the base parameters cannot absorb (amplitude {:+.2f} of the "
          "probe: {}); its signature is largest in {}",
          c.signature.substr(0, c.signature.find('.')), 100.0 * rc.score, amplitude,
          amplitude > 0 ? "same sense as the mismatch" : "opposite sense: it would make the fit worse", where);
      log(fmt::format("   {}: score {:.3f} (amplitude {:+.2f})", name, rc.score, amplitude));
      // Where its re-calibration also starts (linearised_start.hpp).
      linearisation_.signatures[name] = sig;
      auto point = x0c;
      for (const auto& p : c.parameters) point.push_back(coded_off(p));
      const auto li = linearisation_at(c, point, residual, true);
      if (const auto start = linearised_start(li)) rc.linearised_start = calibration::from_coded(sc.free, start->coded);
      r_.ranking.push_back(rc);
    }
    std::stable_sort(r_.ranking.begin(), r_.ranking.end(),
                     [](const RankedCandidate& a, const RankedCandidate& b) { return a.score > b.score; });
  }

  // The linearised joint fits per candidate: the first step and two
  // corrections, a handful of runs beside a re-calibration's tens.
  static constexpr int kLinearisedPoints = 3;

  static double coded_off(const CandidateParameter& p) {
    return calibration::to_coded({{p.key, p.lower, p.upper, p.log_scale}}, {p.off_value})[0];
  }

  // The linearised model's step for candidate c from `point_coded` (base
  // parameters then c's), with the residual measured there.
  LinearisedStartInput linearisation_at(const Candidate& c, std::vector<double> point_coded, Eigen::VectorXd residual,
                                        bool first) const {
    LinearisedStartInput li;
    li.directions = linearisation_.directions;
    li.direction_index = linearisation_.direction_index;
    li.direction_step = linearisation_.direction_step;
    li.residual = std::move(residual);
    li.signature = linearisation_.signatures.at(c.name);
    li.point_coded = std::move(point_coded);
    for (const auto& p : c.parameters) {
      const std::vector<calibration::FreeParameter> one{{p.key, p.lower, p.upper, p.log_scale}};
      li.signature_step_coded.push_back(calibration::to_coded(one, {p.probe_value})[0] - coded_off(p));
    }
    li.require_positive = first;
    return li;
  }

  // The linearised joint fits of candidate rc, each a start and a finalist
  // of its re-calibration (linearised_start.hpp): the first from the base
  // answer, then chord steps (the same directions and signature, the
  // residual measured at the point reached, at the design's first seed),
  // at most kLinearisedPoints, ending when a step moves less than 0.02 in
  // coded units or a run fails. Returns the points (key units) and adds
  // the runs they cost to `runs`.
  std::vector<std::vector<double>> linearised_points(const RankedCandidate& rc, const Candidate& c,
                                                     const CalibrationSpec& sc, calibration::DbEvaluator& ev,
                                                     int run_cap, int& runs) {
    std::vector<std::vector<double>> points;
    if (rc.linearised_start.empty() || !linearisation_.signatures.count(c.name)) return points;
    points.push_back(rc.linearised_start);
    const std::vector<std::uint64_t> seed{d_.seeds.front()};
    const int per_point = static_cast<int>(fitted_.size());
    while (static_cast<int>(points.size()) < kLinearisedPoints && !cancelled() && runs + per_point <= run_cap) {
      const auto e = ev.evaluate({points.back()}, fitted_, seed, "linearised " + c.name, calibration::Fidelity::high).front();
      r_.runs_used += e.new_runs;
      runs += e.new_runs;
      const auto v = vector_of(e.runs, sc);
      if (v.empty()) {
        points.pop_back();  // a point whose run failed can neither start nor compete
        break;
      }
      const auto at = calibration::to_coded(sc.free, points.back());
      const Eigen::VectorXd here = Eigen::Map<const Eigen::VectorXd>(v.data(), static_cast<Eigen::Index>(v.size()));
      const auto next = linearised_start(linearisation_at(c, at, linearisation_.recorded - here, false));
      if (!next) break;
      double moved = 0.0;
      for (std::size_t j = 0; j < at.size(); ++j) moved = std::max(moved, std::abs(next->coded[j] - at[j]));
      if (moved < 0.02) break;
      points.push_back(calibration::from_coded(sc.free, next->coded));
    }
    return points;
  }

  // The calibrated strength of the candidate's effect relative to its
  // probe's: the coded distance of the fitted value from its off value over
  // the probe's (catalog.hpp), the weakest of its parameters.
  double strength_of(const Candidate& c, const std::vector<double>& fitted) const {
    double strength = 1.0;
    for (std::size_t j = 0; j < c.parameters.size(); ++j) {
      const auto& p = c.parameters[j];
      const std::vector<calibration::FreeParameter> one{{p.key, p.lower, p.upper, p.log_scale}};
      const double off = calibration::to_coded(one, {p.off_value})[0];
      const double probe = calibration::to_coded(one, {p.probe_value})[0];
      const double got = calibration::to_coded(one, {fitted[base_.free.size() + j]})[0];
      strength = std::min(strength, std::abs(got - off) / std::max(std::abs(probe - off), 1e-12));
    }
    return strength;
  }

  // Rule b's measurements: the cells of the candidate's map beyond the
  // family-wise multiplier (decision_rules.hpp: the map is one question;
  // the scatter pooled with the base map's cell, mismatch_map.hpp
  // cell_test) on the pieces where its signature is largest, and those
  // beyond it that were not significant in the base's map.
  void mismatch_left(const MismatchMap& after, const RankedCandidate& rc, CandidateMeasurements& m) const {
    const int cells = static_cast<int>(after.cells.size());
    for (const auto& c : after.cells) {
      const auto base = std::find_if(r_.mismatch.cells.begin(), r_.mismatch.cells.end(), [&](const MismatchCell& b) {
        return b.curve == c.curve && b.range == c.range && b.confining_pressure_kPa == c.confining_pressure_kPa;
      });
      const CellTest test = cell_test(c, base == r_.mismatch.cells.end() ? nullptr : &*base);
      const double z = family_wise_multiplier(cells, spec_.rules.significance, test.degrees_of_freedom);
      if (!std::isfinite(z) || !(test.statistic > z)) continue;
      const CurvePiece piece{c.curve, c.confining_pressure_kPa};
      if (std::find(rc.signature_where.begin(), rc.signature_where.end(), piece) != rc.signature_where.end())
        m.remaining_cells.push_back(cell_name(c));
      const bool was = std::any_of(r_.mismatch.cells.begin(), r_.mismatch.cells.end(), [&](const MismatchCell& b) {
        return b.significant && b.curve == c.curve && b.range == c.range &&
               b.confining_pressure_kPa == c.confining_pressure_kPa;
      });
      if (!was) m.new_cells.push_back(cell_name(c));
    }
  }

  // The recordings' critical-state angle (mean over the fitted tests), else
  // the base answer's: the phi of the class's envelope (material_class.hpp).
  double critical_state_angle_deg() const {
    std::vector<double> recorded, simulated;
    for (int t : fitted_) {
      const auto& r = base_.targets[static_cast<std::size_t>(t)].responses;
      if (const auto it = r.find("phi_cs_deg"); it != r.end() && std::isfinite(it->second)) recorded.push_back(it->second);
      if (const auto* run = run_of(r_.base.best_runs, t))
        if (const auto it = run->responses.find("phi_cs_deg"); it != run->responses.end() && std::isfinite(it->second))
          simulated.push_back(it->second);
    }
    return !recorded.empty() ? mean_of(recorded) : mean_of(simulated);
  }

  // Rule c's measurement: the deviator at failure of a drained test at the
  // plausibility pressure at the fitted values, at the design's first seed
  // and the replicate seeds, on the lowest-pressure test's specimen. No run
  // when the class sets no limit. Empty (untested) when the budget cannot
  // pay for it or a run fails.
  std::optional<CandidateMeasurements::Plausibility> plausibility(const CalibrationSpec& sc,
                                                                  const std::vector<double>& fitted, std::string& why) {
    CandidateMeasurements::Plausibility p;
    const double s3 = spec_.rules.plausibility_pressure_kPa;
    p.allowed_kPa = largest_deviator_at_failure_kPa(r_.material_class, s3, critical_state_angle_deg());
    if (!std::isfinite(p.allowed_kPa)) {
      p.deviator_kPa = kNaN;
      return p;
    }
    std::vector<std::uint64_t> seeds{d_.seeds.front()};
    seeds.insert(seeds.end(), replicate_seeds_.begin(), replicate_seeds_.end());
    if (budget_left() < static_cast<int>(seeds.size())) {
      why = fmt::format("no budget left for its {} plausibility runs", seeds.size());
      return std::nullopt;
    }
    CalibrationSpec low = sc;
    calibration::Target t = base_.targets[static_cast<std::size_t>(fitted_.front())];
    t.confining_pressure_kPa = s3;
    t.curve.reset();
    t.responses.clear();
    t.source = "plausibility";
    t.held_out = false;
    low.targets = {t};
    calibration::DbEvaluator ev(d_, low, db_, ex_, o_.runner, d_.name, &resumed_);
    const auto e = ev.evaluate({fitted}, {0}, seeds, "plausibility", calibration::Fidelity::high).front();
    r_.runs_used += e.new_runs;
    std::vector<double> q;
    for (const auto& run : e.runs)
      if (const auto it = run.responses.find("q_peak_kPa"); run.ok && it != run.responses.end()) q.push_back(it->second);
    if (q.size() != seeds.size()) {
      why = "a plausibility run failed";
      return std::nullopt;
    }
    p.seeds = static_cast<int>(q.size());
    p.deviator_kPa = mean_of(q);
    double ss = 0.0;
    for (double x : q) ss += (x - p.deviator_kPa) * (x - p.deviator_kPa);
    p.scatter_kPa = q.size() > 1 ? std::sqrt(ss / static_cast<double>(q.size() - 1)) : 0.0;
    return p;
  }

  void mark_untested(RankedCandidate& rc, const std::string& why, DecisionInput& in) {
    rc.status = "untested";
    rc.untested = why;
    in.untested.push_back({rc.name, why});
  }

  void model(DecisionInput& in) {
    const double m0 = r_.rmse_before;
    const double n_eff = static_cast<double>(r_.independent_cells);
    for (const auto& rc : r_.ranking)
      if (rc.status == "untested") in.untested.push_back({rc.name, rc.untested});
    std::vector<RankedCandidate*> leading;
    for (auto& rc : r_.ranking)
      if (rc.status == "not_modelled" && rc.score >= spec_.rules.min_score &&
          static_cast<int>(leading.size()) < spec_.leading)
        leading.push_back(&rc);
    std::vector<std::optional<calibration::CalibrationResult>> results(leading.size());
    std::vector<RankedCandidate*> judged;
    for (std::size_t i = 0; i < leading.size(); ++i) {
      RankedCandidate& rc = *leading[i];
      if (cancelled()) {
        mark_untested(rc, "interrupted", in);
        continue;
      }
      const Candidate& c = *find_candidate(rc.name);
      CalibrationSpec sc = with_candidate(base_, c);
      const int share = budget_left() / static_cast<int>(leading.size() - i);
      if (share < least_calibration_runs(sc.free.size())) {
        r_.budget_exhausted = true;
        mark_untested(rc, fmt::format("no budget left to re-calibrate it ({} runs left)", budget_left()), in);
        continue;
      }
      sc.budget_runs = share;
      // The re-calibrations share [diagnosis] budget_runs; the particle-step
      // budget of [calibration] bounds the base calibration alone.
      sc.budget_particle_steps.reset();
      log(fmt::format("== re-calibrating with {} ({} runs at most)", rc.name, share));
      calibration::DbEvaluator ev(d_, sc, db_, ex_, o_.runner, d_.name, &resumed_);
      // A line through the base answer along each of the candidate's
      // parameters (coded -0.5, 0, +0.5, the others at the base answer):
      // the surrogate then knows how the fit responds to the candidate
      // where the base fit is, which a few space-filling points in a space
      // of one more dimension do not tell it.
      auto copts = calibrate_options(sc);
      // First the joint fits of the linearised model (linearised_start.hpp),
      // which move the base parameters back as the candidate takes over;
      // they compete with the search's best for its answer at a packing
      // neither was searched on (CalibrateOptions::finalists).
      // Their runs come out of what the search could spare beyond its
      // least and the choice among finalists, at most a quarter of the share.
      const int spare = share - least_calibration_runs(sc.free.size()) -
                        static_cast<int>(fitted_.size()) * (1 + kLinearisedPoints);
      int linearised_runs = 0;
      const auto joint = linearised_points(rc, c, sc, ev, std::clamp(spare, 0, share / 4), linearised_runs);
      sc.budget_runs = share - linearised_runs;
      for (const auto& x : joint) {
        std::string at;
        for (std::size_t j = 0; j < sc.free.size(); ++j)
          at += fmt::format("{}{} = {:.4g}", at.empty() ? "" : ", ", sc.free[j].key, x[j]);
        log("   linearised joint fit: " + at);
        copts.initial_points.push_back(x);
      }
      copts.finalists = joint;
      // A finalist more than Q above the search's best at the design's seed
      // cannot win the choice (CalibrateOptions::finalist_margin); its runs
      // go to the search instead.
      copts.finalist_margin = r_.packing_quantile;
      for (std::size_t j = base_.free.size(); j < sc.free.size(); ++j)
        for (double t : {-0.5, 0.0, 0.5}) {
          auto xc = calibration::to_coded(base_.free, r_.base.best);
          xc.resize(sc.free.size(), 0.0);
          xc[j] = t;
          copts.initial_points.push_back(calibration::from_coded(sc.free, xc));
        }
      auto res = calibration::calibrate(sc, d_.seeds, ev, copts);
      r_.runs_used += res.runs_used;
      rc.recalibrated = true;
      rc.stop_reason = res.stop_reason;
      if (const std::string lost = failed_runs_summary(res); !lost.empty()) rc.evidence += "; re-calibration: " + lost;
      if (res.best.empty()) {
        mark_untested(rc, "its re-calibration found no successful run", in);
        continue;
      }
      for (std::size_t j = 0; j < sc.free.size(); ++j) rc.parameters.push_back({sc.free[j].key, res.best[j]});
      rc.on_bound = calibration::keys_on_bound(res.free, res.best);
      // Judged as the base was: at the same replicate seeds, paired seed by
      // seed, so the comparison is between models on the same packings and
      // neither side profits from the search's luck.
      const auto after = judged_misfits(res);
      rc.misfit_after = after.empty() ? res.best_misfit : mean_of(after);
      if (after.size() != r_.base_judged.size() || after.empty()) {
        mark_untested(rc, "its replicate runs are incomplete", in);
        continue;
      }
      CandidateMeasurements m;
      m.name = rc.name;
      m.held_beyond_physical_range = held_beyond(calibration::beyond_physical_range(res));
      m.signature_energy = rc.signature_energy;
      for (std::size_t j = 0; j < after.size(); ++j) m.paired_gains.push_back(r_.base_judged[j] - after[j]);
      m.misfit = rc.misfit_after;
      m.aic_change = n_eff * std::log(m.misfit * m.misfit / (m0 * m0)) + 2.0 * static_cast<double>(c.parameters.size());
      rc.aic_change = m.aic_change;
      m.strength = strength_of(c, res.best);
      mismatch_left(map_of(res, false), rc, m);
      // Rule c costs DEM runs: measured only when the rest passed (judge()
      // lists a missing plausibility as a failure, so the other rules are
      // read one by one here).
      const auto before_plausibility = judge(m, m0, r_.packing_quantile, spec_.rules);
      if (before_plausibility.beyond_noise && before_plausibility.fits_within_scatter &&
          before_plausibility.mismatch_resolved && before_plausibility.aic_better &&
          m.held_beyond_physical_range.empty()) {
        std::string why;
        m.plausibility = plausibility(sc, res.best, why);
        if (!m.plausibility) {
          mark_untested(rc, why, in);
          continue;
        }
      }
      rc.measured = m;
      rc.verdict = judge(m, m0, r_.packing_quantile, spec_.rules);
      const auto& v = *rc.verdict;
      std::string held;
      for (const auto& key : rc.on_bound) held += (held.empty() ? "" : ", ") + key;
      rc.evidence += fmt::format(
          "; modelled: misfit at {} replicate packings {:.4f} -> {:.4f} (packing quantile {:.4f}; paired gain {:.4f} +- "
          "{:.4f}, t = {:.2f} against {:.2f}), AIC change {:+.1f}, strength {:.2f} of the probe{}{}",
          after.size(), m0, m.misfit, r_.packing_quantile, v.gain, v.gain_error, v.t, v.t_needed, m.aic_change,
          m.strength, held.empty() ? "" : "; on a bound: " + held,
          v.failed.empty() ? "" : "; fails: " + [&] {
            std::string f;
            for (const auto& x : v.failed) f += (f.empty() ? "" : "; ") + x;
            return f;
          }());
      rc.status = v.qualifies ? "qualifies" : !v.implausible.empty() ? "implausible" : "ruled_out";
      in.modelled.push_back({m, v});
      results[i] = std::move(res);
      judged.push_back(&rc);
    }
    decision_ = decide(in);
    decided_ = true;
    if (decision_.chosen >= 0) {
      RankedCandidate& rc = *judged[static_cast<std::size_t>(decision_.chosen)];
      const auto at = static_cast<std::size_t>(std::find(leading.begin(), leading.end(), &rc) - leading.begin());
      r_.chosen = std::move(results[at]);
      r_.rmse_after = rc.misfit_after;
      for (auto& tc : r_.curves)
        if (const auto* curve = best_curve_at(*r_.chosen, tc.confining_pressure_kPa)) {
          tc.after = *curve;
          tc.has_after = true;
        }
    }
    if (decision_.best_partial >= 0) {
      RankedCandidate& rc = *judged[static_cast<std::size_t>(decision_.best_partial)];
      r_.best_partial = rc.name;
      r_.best_partial_gain = in.modelled[static_cast<std::size_t>(decision_.best_partial)].second.gain;
      const auto at = static_cast<std::size_t>(std::find(leading.begin(), leading.end(), &rc) - leading.begin());
      r_.best_partial_calibration = std::move(results[at]);
      for (auto& tc : r_.curves)
        if (const auto* curve = best_curve_at(*r_.best_partial_calibration, tc.confining_pressure_kPa)) {
          tc.partial = *curve;
          tc.has_partial = true;
        }
    }
  }

  // The curve of a calibration's answer at a fitted confining pressure
  // (its first successful best run there), or null.
  const engine::TestCurve* best_curve_at(const calibration::CalibrationResult& c, double pressure_kPa) const {
    for (const auto& run : c.best_runs)
      if (run.ok && base_.targets[static_cast<std::size_t>(run.target)].confining_pressure_kPa == pressure_kPa)
        return &run.curve;
    return nullptr;
  }

  // The findings that count against an answer, for the declared class
  // (material_class.hpp held_beyond_physical_range).
  std::vector<std::string> held_beyond(const std::vector<calibration::BeyondPhysicalRange>& beyond) const {
    return held_beyond_physical_range(r_.material_class, beyond);
  }

  // " The base answer holds mu = 0.73 (valley 0.66 to 0.8; physical range
  // 0.1 to 0.5: source): a value no grain of dry_sand has." Each finding
  // says whether it counts (material_class.hpp held_beyond_physical_range);
  // empty when there is none.
  std::string beyond_physical_text(const std::string& whose,
                                   const std::vector<calibration::BeyondPhysicalRange>& beyond) const {
    if (beyond.empty()) return "";
    const bool binds = grain_ranges_apply(r_.material_class);
    std::string values;
    for (const auto& b : beyond) {
      const std::string valley =
          b.valley ? fmt::format("valley {:.4g} to {:.4g}; ", (*b.valley)[0], (*b.valley)[1]) : "no valley measured; ";
      const std::string verdict =
          !binds ? fmt::format("the class {} declares no grain ranges, so it does not count against the answer",
                               to_string(r_.material_class))
          : b.whole_valley_beyond ? fmt::format("a value no grain of {} has", to_string(r_.material_class))
          : b.valley ? "its valley reaches back into the range: the recordings cannot tell it from a physical value"
                     : "without a valley it cannot be judged";
      values += fmt::format("{}{} = {:.4g} ({}physical range {:g} to {:g}: {}): {}", values.empty() ? "" : "; ", b.key,
                            b.value, valley, b.physical_min, b.physical_max, b.source, verdict);
    }
    return fmt::format(" Beyond the physical range, the {} holds {}.", whose, values);
  }

  DiagnosisResult finish(const DecisionInput& in) {
    if (!decided_) decision_ = decide(in);
    r_.missing_physics = decision_.missing_physics;
    r_.remaining_mismatch = decision_.remaining_mismatch;
    r_.equivalent_explanations = decision_.equivalent_explanations;
    r_.telling_apart = decision_.telling_apart;
    for (auto& rc : r_.ranking)
      if (rc.status == "qualifies") rc.status = rc.name == r_.missing_physics ? "named" : "equivalent";
    if (const Candidate* c = find_candidate(r_.missing_physics)) {
      std::string params;
      for (const auto& rc : r_.ranking)
        if (rc.name == c->name)
          for (const auto& [k, v] : rc.parameters) params += fmt::format("{}{} = {:.4g}", params.empty() ? "" : ", ", k, v);
      r_.conclusion = fmt::format("missing physics: {} ({}). {} Modelled with {}: misfit {:.4f} -> {:.4f} ({:.0f} % "
                                  "lower). {}",
                                  c->name, c->title, c->meaning.substr(0, c->meaning.find('.') + 1), params, r_.rmse_before,
                                  r_.rmse_after, 100.0 * (1.0 - r_.rmse_after / r_.rmse_before), decision_.reason);
    } else {
      r_.conclusion = (r_.missing_physics == kAnswerNone ? "" : "unexplained: ") + decision_.reason;
    }
    if (r_.chosen && !r_.chosen->best.empty())
      r_.chosen_beyond_physical_range = calibration::beyond_physical_range(*r_.chosen);
    r_.conclusion += beyond_physical_text("base answer", r_.base_beyond_physical_range);
    if (r_.chosen) r_.conclusion += beyond_physical_text(r_.missing_physics + "'s answer", r_.chosen_beyond_physical_range);
    return std::move(r_);
  }

  const Design& d_;
  CalibrationSpec base_;
  const DiagnosisSpec& spec_;
  results_db::ResultsDb& db_;
  Executor& ex_;
  const DiagnoseOptions& o_;
  // The runs stored since this diagnosis first began (an earlier attempt),
  // replayed as they are asked for again, so one run again gives its answer.
  calibration::ResumedRuns resumed_;
  std::vector<int> fitted_;
  std::vector<std::vector<double>> grids_;
  std::vector<std::uint64_t> replicate_seeds_;
  Decision decision_;
  bool decided_ = false;
  DiagnosisResult r_;
  // The linearised model at the base answer (signatures(), step 4): where
  // each candidate's re-calibration also starts (linearised_start.hpp).
  struct Linearisation {
    Eigen::MatrixXd directions;
    std::vector<int> direction_index;
    std::vector<double> direction_step;
    Eigen::VectorXd recorded;
    std::map<std::string, Eigen::VectorXd> signatures;
  };
  Linearisation linearisation_;
};

}  // namespace

DiagnosisResult diagnose(const Design& design, const calibration::CalibrationSpec& base_spec,
                         const DiagnosisSpec& spec, results_db::ResultsDb& db, Executor& executor,
                         const DiagnoseOptions& options) {
  return Driver(design, base_spec, spec, db, executor, options).run();
}

}  // namespace triaxcal::study::diagnosis
