// The diagnosis driver (diagnose.hpp has the method).
#include "study/diagnosis/diagnose.hpp"

#include <algorithm>
#include <cmath>
#include <fmt/core.h>
#include <limits>
#include <nlohmann/json.hpp>

#include <Eigen/Dense>

#include "engine/core/errors.hpp"
#include "engine/protocol/spec_access.hpp"
#include "study/calibration/db_evaluator.hpp"
#include "study/calibration/run_cost.hpp"
#include "study/design_reader.hpp"
#include "study/diagnosis/catalog.hpp"
#include "study/json_number.hpp"

namespace triaxcal::study::diagnosis {
namespace {
using calibration::CalibrationSpec;
using calibration::Evaluation;
using calibration::TestRun;
constexpr double kNaN = std::numeric_limits<double>::quiet_NaN();

constexpr std::array kKeys{"candidates", "budget_runs", "leading", "min_score", "none_ratio"};
constexpr int kJudgeSeeds = 3;
// The least calibrated strength of an effect, relative to its probe, that
// counts as the effect being on (diagnose.hpp). End restraint saturates
// early (platen friction 0.09 gave most of 0.6's restraint on a short
// specimen), so the bar is low; a concealed control's sliver of cohesion
// (0.04 of the probe) stays below it.
constexpr double kMinStrength = 0.1;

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

const TestRun* run_of(const std::vector<TestRun>& runs, int target) {
  for (const auto& r : runs)
    if (r.target == target && r.ok) return &r;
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

class Driver {
 public:
  Driver(const Design& d, const CalibrationSpec& base, const DiagnosisSpec& spec, results_db::ResultsDb& db,
         Executor& ex, const DiagnoseOptions& o)
      : d_(d), base_(base), spec_(spec), db_(db), ex_(ex), o_(o) {
    // The scatter is the yardstick, and the replicate packings at the
    // answer are also the unbiased judges of a candidate (below): three.
    base_.replicate_seeds = std::max(base_.replicate_seeds, kJudgeSeeds);
    for (std::size_t i = 0; i < base_.targets.size(); ++i)
      if (!base_.targets[i].held_out) fitted_.push_back(static_cast<int>(i));
    for (int t : fitted_)
      if (!base_.targets[static_cast<std::size_t>(t)].curve)
        throw engine::InputError(d.path + ": diagnosis needs recorded curves ([calibration] recordings), not targets");
    for (int t : fitted_)
      grids_.push_back(calibration::strain_grid(base_.targets[static_cast<std::size_t>(t)], d.base.final_axial_strain,
                                                base_.grid_points));
  }

  DiagnosisResult run() {
    log("== base calibration");
    calibration::DbEvaluator ev0(d_, base_, db_, ex_, o_.runner, d_.name);
    r_.base = calibration::calibrate(base_, d_.seeds, ev0, calibrate_options(base_));
    r_.runs_used += r_.base.runs_used;
    r_.rmse_before = r_.rmse_after = r_.base.best_misfit;
    r_.replicate_scatter = r_.base.replicate_scatter;
    if (r_.base.best.empty()) {
      r_.conclusion = "the base calibration found no successful run: nothing can be diagnosed";
      return std::move(r_);
    }
    // A base answer held by a bound (the one rule, analysis/bounds.hpp)
    // leaves a mismatch that wider bounds might remove: the diagnosis says
    // so beside whatever it names.
    r_.base_on_bound = calibration::keys_on_bound(r_.base.free, r_.base.best);
    for (const auto& key : r_.base_on_bound)
      r_.notes.push_back(fmt::format("the base answer has {} on a bound: part of the mismatch may be the bound's, not "
                                     "missing physics",
                                     key));
    build_mismatch();
    base_judged_ = judged_misfits(r_.base);
    if (!base_judged_.empty()) r_.rmse_before = r_.rmse_after = mean(base_judged_);
    const double m0 = r_.rmse_before, s = r_.base.replicate_scatter;
    if (s > 0.0 && m0 <= spec_.none_ratio * s) {
      r_.conclusion = fmt::format(
          "nothing is missing: the calibrated base model's misfit {:.4f} is within {:g} x the replicate scatter "
          "{:.4f} (the difference between two packings of the same model)",
          m0, spec_.none_ratio, s);
      for (const auto& name : spec_.candidates)
        r_.ranking.push_back({name, 0.0, "not examined: the base model already fits within the replicate scatter"});
      return std::move(r_);
    }
    signatures(ev0);
    model();
    return std::move(r_);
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

  static double mean(const std::vector<double>& v) {
    double m = 0.0;
    for (double x : v) m += x;
    return v.empty() ? kNaN : m / static_cast<double>(v.size());
  }

  // The overall misfit of a calibration's answer at each replicate seed
  // (the "replicate" evaluation): packings the search never saw, so these
  // are unbiased where the best verified misfit is the luckiest of many.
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

  void build_mismatch() {
    std::vector<MismatchInput> in;
    const Evaluation* rep = nullptr;
    for (const auto& e : r_.base.history)
      if (e.origin == "replicate") rep = &e;
    for (int t : fitted_) {
      const auto* best = run_of(r_.base.best_runs, t);
      if (best == nullptr) continue;
      MismatchInput m;
      m.confining_pressure_kPa = base_.targets[static_cast<std::size_t>(t)].confining_pressure_kPa;
      m.recorded = *base_.targets[static_cast<std::size_t>(t)].curve;
      m.simulated.push_back(best->curve);
      if (rep)
        if (const auto* rr = run_of(rep->runs, t)) m.simulated.push_back(rr->curve);
      in.push_back(m);
      DiagnosisResult::TestCurves tc;
      tc.confining_pressure_kPa = m.confining_pressure_kPa;
      tc.recorded = m.recorded;
      tc.before = best->curve;
      r_.curves.push_back(tc);
    }
    try {
      r_.mismatch = mismatch_map(in);
    } catch (const std::exception& e) {
      r_.notes.push_back(std::string("mismatch map: ") + e.what());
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
    const auto x0c = calibration::to_coded(base_.free, r_.base.best);
    const int per_probe = static_cast<int>(fitted_.size());
    for (int i = 0; i < k && !cancelled(); ++i) {
      if (budget_left() < per_probe) {
        r_.budget_exhausted = true;
        r_.notes.push_back("the budget ran out during the base-direction runs");
        break;
      }
      auto xc = x0c;
      xc[static_cast<std::size_t>(i)] += xc[static_cast<std::size_t>(i)] > 0.5 ? -0.3 : 0.3;
      const auto e = ev0.evaluate({calibration::from_coded(base_.free, xc)}, fitted_, seed, "direction", calibration::Fidelity::high).front();
      r_.runs_used += e.new_runs;
      const auto v = vector_of(e.runs, base_);
      if (v.empty()) {
        r_.notes.push_back("a base-direction run failed: " + base_.free[static_cast<std::size_t>(i)].key + " left out");
        continue;
      }
      J.conservativeResize(n, J.cols() + 1);
      J.col(J.cols() - 1) = as_eigen(v) - b;
    }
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
        r_.ranking.push_back(rc);
        continue;
      }
      if (cancelled()) break;
      if (budget_left() < per_probe) {
        r_.budget_exhausted = true;
        rc.evidence = "not probed: the diagnosis budget ran out";
        r_.ranking.push_back(rc);
        continue;
      }
      const CalibrationSpec sc = with_candidate(base_, c);
      calibration::DbEvaluator ev(d_, sc, db_, ex_, o_.runner, d_.name);
      std::vector<double> x = r_.base.best;
      for (const auto& p : c.parameters) x.push_back(p.probe_value);
      const auto e = ev.evaluate({x}, fitted_, seed, "probe " + name, calibration::Fidelity::high).front();
      r_.runs_used += e.new_runs;
      const auto v = vector_of(e.runs, sc);
      if (v.empty()) {
        rc.evidence = "the probe run failed: no signature";
        r_.ranking.push_back(rc);
        continue;
      }
      const Eigen::VectorXd sig = as_eigen(v) - b;
      const Eigen::VectorXd ps = project(sig);
      const double dot = ps.dot(pr), ps2 = ps.squaredNorm();
      rc.score = dot > 0.0 && ps2 > 0.0 && pr2 > 0.0 ? dot * dot / (ps2 * pr2) : 0.0;
      const double amplitude = ps2 > 0.0 ? dot / ps2 : 0.0;
      // Where the matched part is largest: the test and curve holding most of
      // the signature's projected energy.
      std::string where;
      double most = -1.0;
      const Eigen::Index g = static_cast<Eigen::Index>(grids_.front().size());
      for (std::size_t i = 0; i < fitted_.size(); ++i)
        for (int curve = 0; curve < 2; ++curve) {
          const double part = ps.segment(static_cast<Eigen::Index>(i) * 2 * g + curve * g, g).squaredNorm();
          if (part > most)
            most = part,
            where = fmt::format("{} at {:g} kPa", curve == 0 ? "q/sigma3" : "eps_v",
                                base_.targets[static_cast<std::size_t>(fitted_[i])].confining_pressure_kPa);
        }
      std::string probe;
      for (const auto& p : c.parameters) probe += fmt::format("{}{} = {:g}", probe.empty() ? "" : ", ", p.key, p.probe_value);
      rc.evidence = fmt::format(
          "its signature ({}) explains {:.0f} % of the mismatch the base parameters cannot absorb (amplitude {:+.2f} of the "
          "probe: {}); its signature is largest in {}",
          c.signature.substr(0, c.signature.find('.')), 100.0 * rc.score, amplitude,
          amplitude > 0 ? "same sense as the mismatch" : "opposite sense: it would make the fit worse", where);
      log(fmt::format("   {}: score {:.3f} (amplitude {:+.2f})", name, rc.score, amplitude));
      r_.ranking.push_back(rc);
    }
    std::stable_sort(r_.ranking.begin(), r_.ranking.end(),
                     [](const RankedCandidate& a, const RankedCandidate& b) { return a.score > b.score; });
  }

  void model() {
    const double m0 = r_.rmse_before, s = std::max(r_.base.replicate_scatter, 0.0);
    const double n_eff = 10.0 * static_cast<double>(fitted_.size());
    std::vector<RankedCandidate*> leading;
    for (auto& rc : r_.ranking)
      if (rc.not_applicable.empty() && rc.score >= spec_.min_score && static_cast<int>(leading.size()) < spec_.leading)
        leading.push_back(&rc);
    if (leading.empty()) {
      r_.conclusion = fmt::format(
          "no candidate's signature explains {:.0f} % or more of the mismatch the base parameters cannot absorb: "
          "the mismatch (misfit {:.4f} against a replicate scatter of {:.4f}) is not one the catalog can name",
          100.0 * spec_.min_score, m0, s);
      return;
    }
    double best_aic = 0.0, chosen_misfit = kNaN;
    RankedCandidate* chosen = nullptr;
    std::optional<calibration::CalibrationResult> chosen_result;
    for (std::size_t i = 0; i < leading.size() && !cancelled(); ++i) {
      RankedCandidate& rc = *leading[i];
      const Candidate& c = *find_candidate(rc.name);
      CalibrationSpec sc = with_candidate(base_, c);
      const int share = budget_left() / static_cast<int>(leading.size() - i);
      const int per_point = static_cast<int>(fitted_.size() * d_.seeds.size());
      if (share < per_point * (2 * static_cast<int>(sc.free.size()) + 3)) {
        r_.budget_exhausted = true;
        r_.notes.push_back(fmt::format("no budget left to re-calibrate {} ({} runs left)", rc.name, budget_left()));
        break;
      }
      sc.budget_runs = share;
      // The re-calibrations share [diagnosis] budget_runs; the particle-step
      // budget of [calibration] bounds the base calibration alone.
      sc.budget_particle_steps.reset();
      log(fmt::format("== re-calibrating with {} ({} runs at most)", rc.name, share));
      calibration::DbEvaluator ev(d_, sc, db_, ex_, o_.runner, d_.name);
      // A line through the base answer along each of the candidate's
      // parameters (coded -0.5, 0, +0.5, the others at the base answer):
      // the surrogate then knows how the fit responds to the candidate
      // where the base fit is, which a few space-filling points in a space
      // of one more dimension do not tell it.
      auto copts = calibrate_options(sc);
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
      if (res.best.empty()) continue;
      for (std::size_t j = 0; j < sc.free.size(); ++j) rc.parameters.push_back({sc.free[j].key, res.best[j]});
      rc.on_bound = calibration::keys_on_bound(res.free, res.best);
      // Judged as the base was: at the same replicate seeds (its own
      // calibration ran them at its answer), paired seed by seed, so the
      // comparison is between models on the same packings and neither
      // side profits from the search's luck.
      const auto judged = judged_misfits(res);
      const int extra = static_cast<int>(c.parameters.size());
      if (judged.size() != base_judged_.size() || judged.empty()) {
        rc.misfit_after = res.best_misfit;
        rc.evidence += "; modelled, but its replicate runs are incomplete: not judged";
        continue;
      }
      std::vector<double> diff;
      for (std::size_t j = 0; j < judged.size(); ++j) diff.push_back(base_judged_[j] - judged[j]);
      const double gain = mean(diff);
      double var = 0.0;
      for (double d : diff) var += (d - gain) * (d - gain);
      const double se = diff.size() > 1 ? std::sqrt(var / static_cast<double>(diff.size() - 1) / static_cast<double>(diff.size())) : kNaN;
      const double m_c = mean(judged);
      rc.misfit_after = m_c;
      rc.aic_change = n_eff * std::log(m_c * m_c / (m0 * m0)) + 2.0 * extra;
      // Beyond noise: a one-sided paired t test at 5 % (t > 2.92 with three
      // pairs: the candidate's packings are not the base's, even at one
      // seed, since the physics acts while the specimen is prepared), a
      // gain of a tenth of the base misfit, and the effect really on: its
      // calibrated strength at least kMinStrength of the probe's (coded distance
      // from the effect's off value), not a sliver that only reshuffles the
      // packing.
      double strength = 1.0;
      for (std::size_t j = 0; j < c.parameters.size(); ++j) {
        const auto& p = c.parameters[j];
        const std::vector<calibration::FreeParameter> one{{p.key, p.lower, p.upper, p.log_scale}};
        const double off = calibration::to_coded(one, {p.off_value})[0];
        const double probe = calibration::to_coded(one, {p.probe_value})[0];
        const double got = calibration::to_coded(one, {res.best[base_.free.size() + j]})[0];
        strength = std::min(strength, std::abs(got - off) / std::max(std::abs(probe - off), 1e-12));
      }
      const bool beyond_noise = gain > 2.92 * se && gain > 0.1 * m0 && strength >= kMinStrength;
      std::string held;
      for (const auto& key : rc.on_bound) held += (held.empty() ? "" : ", ") + key;
      rc.evidence += fmt::format(
          "; modelled: misfit at {} replicate packings {:.4f} -> {:.4f} (paired gain {:.4f} +- {:.4f}), AIC change "
          "{:+.1f}, strength {:.2f} of the probe{}{}",
          judged.size(), m0, m_c, gain, se, rc.aic_change, strength,
          !beyond_noise ? (strength < kMinStrength ? " (too weak to be the effect: the gain is packing noise)"
                                          : " (the gain is within the replicate scatter)")
                        : "",
          held.empty() ? "" : "; on a bound: " + held);
      if (rc.aic_change < best_aic && beyond_noise) {
        best_aic = rc.aic_change;
        chosen = &rc;
        chosen_result = std::move(res);
        chosen_misfit = m_c;
      }
    }
    if (chosen == nullptr) {
      r_.conclusion = fmt::format(
          "none of the leading candidates improves the fit by more than its extra parameters cost (AIC) and the "
          "replicate scatter allows: no missing physics is named (base misfit {:.4f}, scatter {:.4f})",
          m0, s);
      return;
    }
    const Candidate& c = *find_candidate(chosen->name);
    r_.missing_physics = chosen->name;
    r_.rmse_after = chosen_misfit;
    std::string params;
    for (const auto& [k, v] : chosen->parameters) params += fmt::format("{}{} = {:.4g}", params.empty() ? "" : ", ", k, v);
    r_.conclusion = fmt::format("missing physics: {} ({}). {} Modelled with {}: misfit {:.4f} -> {:.4f} ({:.0f} % lower).",
                                c.name, c.title, c.meaning.substr(0, c.meaning.find('.') + 1), params, m0,
                                r_.rmse_after, 100.0 * (1.0 - r_.rmse_after / m0));
    for (auto& tc : r_.curves) {
      for (const auto& run : chosen_result->best_runs)
        if (run.ok && base_.targets[static_cast<std::size_t>(run.target)].confining_pressure_kPa == tc.confining_pressure_kPa) {
          tc.after = run.curve;
          tc.has_after = true;
          break;
        }
    }
    r_.chosen = std::move(chosen_result);
  }

  const Design& d_;
  CalibrationSpec base_;
  const DiagnosisSpec& spec_;
  results_db::ResultsDb& db_;
  Executor& ex_;
  const DiagnoseOptions& o_;
  std::vector<int> fitted_;
  std::vector<std::vector<double>> grids_;
  std::vector<double> base_judged_;
  DiagnosisResult r_;
};

}  // namespace

DiagnosisSpec read_diagnosis_spec(const Design& design) {
  DiagnosisSpec s;
  for (const auto& c : catalog()) s.candidates.push_back(c.name);
  const toml::node* node = design.extra.get("diagnosis");
  if (node == nullptr) return s;
  const detail::Locator where(design.path.empty() ? design.name : design.path);
  if (!node->is_table()) where.fail(node->source(), "diagnosis must be a table");
  for (const auto& [k, v] : *node->as_table()) {
    const std::string key(k.str());
    if (std::find(kKeys.begin(), kKeys.end(), key) == kKeys.end())
      where.fail(v.source(), fmt::format("diagnosis.{}: unknown key {}", key, detail::suggestion(key, kKeys)));
    if (key == "candidates") {
      const auto* a = v.as_array();
      if (a == nullptr || a->empty()) where.fail(v.source(), "diagnosis.candidates must be a non-empty list of catalog names");
      std::vector<std::string> names;
      for (const auto& e : *a) {
        const auto* str = e.as_string();
        if (str == nullptr || find_candidate(str->get()) == nullptr)
          where.fail(detail::located(e, v), fmt::format("diagnosis.candidates: {} is not in the catalog ({})",
                                                        detail::value_text(e), candidate_names()));
        names.push_back(str->get());
      }
      s.candidates.clear();
      for (const auto& c : catalog())  // catalog order, once each
        if (std::find(names.begin(), names.end(), c.name) != names.end()) s.candidates.push_back(c.name);
    } else if (key == "budget_runs" || key == "leading") {
      const auto* i = v.as_integer();
      if (i == nullptr || i->get() < 1 || i->get() > 1000000)
        where.fail(v.source(), fmt::format("diagnosis.{}: {} must be a positive integer", key, detail::value_text(v)));
      (key == "leading" ? s.leading : s.budget_runs) = static_cast<int>(i->get());
    } else {
      const auto x = detail::number_of(v);
      if (!x || !(*x >= 0.0))
        where.fail(v.source(), fmt::format("diagnosis.{}: {} must be a non-negative number", key, detail::value_text(v)));
      (key == "min_score" ? s.min_score : s.none_ratio) = *x;
    }
  }
  return s;
}

DiagnosisResult diagnose(const Design& design, const calibration::CalibrationSpec& base_spec,
                         const DiagnosisSpec& spec, results_db::ResultsDb& db, Executor& executor,
                         const DiagnoseOptions& options) {
  return Driver(design, base_spec, spec, db, executor, options).run();
}

std::string diagnosis_json(const DiagnosisResult& r) {
  using nlohmann::json;
  json j;
  j["missing_physics"] = r.missing_physics;
  json ranking = json::array();
  for (const auto& c : r.ranking) {
    json e = {{"name", c.name}, {"score", number_or_null(c.score)}, {"evidence", c.evidence}};
    if (!c.not_applicable.empty()) e["not_applicable"] = c.not_applicable;
    e["recalibrated"] = c.recalibrated;
    if (c.recalibrated) {
      e["misfit_after"] = number_or_null(c.misfit_after);
      e["aic_change"] = number_or_null(c.aic_change);
      json p = json::object();
      for (const auto& [k, v] : c.parameters) p[k] = v;
      e["parameters"] = p;
      e["stop_reason"] = c.stop_reason;
      e["on_bound"] = c.on_bound;
    }
    ranking.push_back(e);
  }
  j["ranking"] = ranking;
  j["rmse_before"] = number_or_null(r.rmse_before);
  j["rmse_after"] = number_or_null(r.rmse_after);
  j["rmse_definition"] =
      "the calibration's verified overall misfit: RMS over tests of the normalised RMSE of q/sigma3 and eps_v on a "
      "common strain grid (calibration.json misfit.definition)";
  j["runs_used"] = r.runs_used;
  j["budget_exhausted"] = r.budget_exhausted;
  j["replicate_scatter"] = number_or_null(r.replicate_scatter);
  j["conclusion"] = r.conclusion;
  json base = json::object();
  for (std::size_t i = 0; i < r.base.best.size(); ++i) base[r.base.free[i].key] = r.base.best[i];
  j["base_parameters"] = base;
  j["base_on_bound"] = r.base_on_bound;
  if (r.chosen) {
    json p = json::object();
    for (std::size_t i = 0; i < r.chosen->best.size(); ++i) p[r.chosen->free[i].key] = r.chosen->best[i];
    j["chosen_parameters"] = p;
  }
  json cells = json::array();
  for (const auto& c : r.mismatch.cells)
    cells.push_back({{"confining_pressure_kPa", c.confining_pressure_kPa}, {"curve", c.curve}, {"range", c.range},
                     {"strain_from", c.strain_from}, {"strain_to", c.strain_to},
                     {"bias", number_or_null(c.bias)}, {"rmse", number_or_null(c.rmse)},
                     {"scatter", number_or_null(c.scatter)}, {"noise_floor", number_or_null(c.noise_floor)},
                     {"significant", c.significant}});
  json resp = json::array();
  for (const auto& c : r.mismatch.responses)
    resp.push_back({{"confining_pressure_kPa", c.confining_pressure_kPa}, {"response", c.response},
                    {"recorded", number_or_null(c.recorded)}, {"simulated", number_or_null(c.simulated)},
                    {"difference", number_or_null(c.difference)}, {"scatter", number_or_null(c.scatter)},
                    {"significant", c.significant}});
  j["mismatch"] = {{"cells", cells}, {"responses", resp}};
  j["notes"] = r.notes;
  return j.dump(2) + "\n";
}

}  // namespace triaxcal::study::diagnosis
