// The calibration loop (issue 6): stored runs and a space-filling design,
// a curve surrogate, NLopt on it, a DEM verification of the candidate,
// refit, until the verified misfit stops improving or the budget is spent;
// or NLopt driving DEM runs directly. Then replicates and held-out tests
// at the answer, and the valley of near-equivalent parameter sets. An
// answer on a bound widens the bound (extend_bounds) and the search goes on
// while the budget, in runs and particle-timesteps, lasts.
#include <algorithm>
#include <map>
#include <cmath>
#include <fmt/core.h>
#include <limits>
#include <optional>
#include <random>

#include <Eigen/Dense>
#include <nlopt.hpp>

#include "engine/core/errors.hpp"

#include "study/analysis/bounds.hpp"
#include "study/calibration/bound_extension.hpp"
#include "study/calibration/calibration.hpp"
#include "study/calibration/optimizer.hpp"
#include "study/calibration/surrogate.hpp"

namespace triaxcal::study::calibration {
namespace {
constexpr double kNaN = std::numeric_limits<double>::quiet_NaN();

double coded_distance(const std::vector<double>& a, const std::vector<double>& b) {
  double s = 0.0;
  for (std::size_t i = 0; i < a.size(); ++i) s += (a[i] - b[i]) * (a[i] - b[i]);
  return std::sqrt(s);
}

// A Latin hypercube in coded space, from a fixed generator (reproducible).
std::vector<std::vector<double>> latin_hypercube(int n, int k, std::uint64_t seed) {
  std::mt19937_64 rng(seed);
  std::uniform_real_distribution<double> u(0.0, 1.0);
  std::vector<std::vector<double>> pts(static_cast<std::size_t>(n), std::vector<double>(static_cast<std::size_t>(k)));
  for (int j = 0; j < k; ++j) {
    std::vector<int> perm(static_cast<std::size_t>(n));
    for (int i = 0; i < n; ++i) perm[static_cast<std::size_t>(i)] = i;
    std::shuffle(perm.begin(), perm.end(), rng);
    for (int i = 0; i < n; ++i)
      pts[static_cast<std::size_t>(i)][static_cast<std::size_t>(j)] =
          -1.0 + 2.0 * (perm[static_cast<std::size_t>(i)] + u(rng)) / n;
  }
  return pts;
}

// Of `candidates`, the one farthest from every point in `taken`.
std::vector<double> farthest(const std::vector<std::vector<double>>& candidates,
                             const std::vector<std::vector<double>>& taken) {
  std::vector<double> best = candidates.front();
  double best_d = -1.0;
  for (const auto& c : candidates) {
    double d = std::numeric_limits<double>::infinity();
    for (const auto& t : taken) d = std::min(d, coded_distance(c, t));
    if (d > best_d) best_d = d, best = c;
  }
  return best;
}

// The misfit of one evaluation over the given targets (NaN when a run failed).
double misfit_over(const Evaluation& e, const std::vector<int>& targets) {
  std::vector<TestMisfit> per_test;
  for (int t : targets) {
    std::vector<TestMisfit> seeds;
    for (const auto& r : e.runs)
      if (r.target == t) {
        if (!r.ok) return kNaN;
        seeds.push_back(r.misfit);
      }
    if (seeds.empty()) return kNaN;
    TestMisfit m;
    m.total = overall_misfit(seeds);
    per_test.push_back(m);
  }
  return overall_misfit(per_test);
}

class Loop {
 public:
  Loop(const CalibrationSpec& spec, const std::vector<std::uint64_t>& seeds, Evaluator& ev, const CalibrateOptions& o)
      : spec_(spec), seeds_(seeds), ev_(ev), o_(o), k_(static_cast<int>(spec.free.size())), cost_(o.run_particle_steps) {
    if (spec.budget_particle_steps && !cost_)
      throw engine::InputError("calibration.budget_particle_steps: no cost model of the runs to hold it to");
    if (o.finalist_margin < 0.0) throw engine::InputError("CalibrateOptions::finalist_margin must not be negative");
    for (std::size_t i = 0; i < spec.targets.size(); ++i)
      (spec.targets[i].held_out ? holdout_ : fitted_).push_back(static_cast<int>(i));
    per_point_ = static_cast<int>(fitted_.size() * seeds_.size());
    replicate_cost_ = spec.replicate_seeds * static_cast<int>(fitted_.size());
    holdout_cost_ = static_cast<int>(holdout_.size() * seeds_.size());
  }

  CalibrationResult run() {
    r_.free = spec_.free;
    r_.notes = spec_.warnings;
    r_.notes.insert(r_.notes.end(), spec_.notes.begin(), spec_.notes.end());
    const auto stored = ev_.stored(fitted_, seeds_, Fidelity::high);
    for (const auto& e : stored) add(e);
    log(fmt::format("{} stored point(s) fit this calibration", stored.size()));
    if (multi_fidelity()) {
      const auto small = ev_.stored(fitted_, seeds_, Fidelity::low);
      for (const auto& e : small) add(e);
      log(fmt::format("{} stored point(s) on the small specimens ({} particles) fit it too", small.size(),
                      spec_.low_fidelity_particles));
    }
    search();
    while (widen_bounds_at_answer()) search();
    finish();
    return std::move(r_);
  }

 private:
  void log(const std::string& s) const {
    if (o_.log) o_.log(s);
  }
  bool cancelled() const { return o_.cancelled && o_.cancelled(); }
  bool multi_fidelity() const { return spec_.low_fidelity_particles > 0 && spec_.mode == Mode::surrogate; }
  // Where the space-filling points run: on the small specimens when the
  // calibration has them (multi-fidelity), else on the design's.
  Fidelity exploring() const { return multi_fidelity() ? Fidelity::low : Fidelity::high; }
  bool can_afford(int points) const { return r_.runs_used + points * per_point_ <= search_budget(); }

  // ---- The choice among finalists (CalibrateOptions::finalists) ----
  bool same_point(const std::vector<double>& a, const std::vector<double>& b) const {
    if (a.size() != b.size()) return false;
    const auto ca = to_coded(spec_.free, a), cb = to_coded(spec_.free, b);
    for (std::size_t i = 0; i < ca.size(); ++i)
      if (std::abs(ca[i] - cb[i]) > 1e-9) return false;
    return true;
  }
  // A finalist's evaluation at the design's seeds, if it has one (a
  // successful one first).
  const Evaluation* finalist_evaluation(const std::vector<double>& v) const {
    const Evaluation* any = nullptr;
    for (const auto& e : r_.history) {
      if (e.fidelity != Fidelity::high || e.origin == "replicate" || e.origin == "selection" ||
          e.origin == "held-out" || !same_point(e.values, v))
        continue;
      if (std::isfinite(e.misfit)) return &e;
      if (!any) any = &e;
    }
    return any;
  }
  // Marks out, for good, each finalist that failed or whose mean misfit
  // per packing (the choice's measure) is more than finalist_margin above
  // the search's best's; called whenever the best may have changed. Out
  // for good, so the reserve below never grows back once the search has
  // spent what it released.
  void rule_out_finalists() {
    finalist_out_.resize(o_.finalists.size(), false);
    if (r_.best.empty()) return;
    const double best = mean_per_seed_misfit(r_.best_runs);
    for (std::size_t f = 0; f < o_.finalists.size(); ++f) {
      if (finalist_out_[f]) continue;
      const Evaluation* e = finalist_evaluation(o_.finalists[f]);
      if (!e) continue;
      finalist_out_[f] = !std::isfinite(e->misfit) || mean_per_seed_misfit(e->runs) > best + o_.finalist_margin;
    }
  }
  bool finalist_ruled_out(std::size_t f) const { return f < finalist_out_.size() && finalist_out_[f]; }
  // The search's best and each finalist not ruled out, once each at the
  // selection seed; nothing when every finalist is out. A finalist that is
  // the search's best for now still counts: a better point would bring it
  // back into the choice.
  int selection_cost() const {
    long alive = 0;
    for (std::size_t f = 0; f < o_.finalists.size(); ++f) alive += finalist_ruled_out(f) ? 0 : 1;
    return alive == 0 ? 0 : static_cast<int>((1 + alive) * static_cast<long>(fitted_.size()));
  }
  // The answer's replicates and held-out tests, and the choice among
  // finalists, are paid for first; the search gets what is left (at least
  // one point). What a finalist out of contention would have cost goes
  // back to the search.
  int search_budget() const {
    return std::max(per_point_, spec_.budget_runs - replicate_cost_ - holdout_cost_ - selection_cost());
  }

  // ---- The budget in particle-timesteps (estimated by the cost model) ----
  // The runs of `targets` at `values` at the design's seeds.
  double steps_at(const std::vector<double>& values, const std::vector<int>& targets, std::size_t seeds,
                  Fidelity fidelity = Fidelity::high) const {
    if (!cost_) return 0.0;
    double s = 0.0;
    for (int t : targets) s += cost_(values, t, fidelity);
    return s * static_cast<double>(seeds);
  }
  // What the answer's replicates and held-out tests cost if `values` is the answer.
  double answer_steps(const std::vector<double>& values) const {
    return steps_at(values, fitted_, static_cast<std::size_t>(spec_.replicate_seeds)) +
           steps_at(values, holdout_, seeds_.size());
  }
  // Whether the particle-step budget pays for one more point at `values`
  // (key units) after `committed` of points already chosen, keeping back
  // the answer's runs at this point or at the best so far, whichever would
  // be the answer.
  bool steps_allow(const std::vector<double>& values, double committed = 0.0,
                   Fidelity fidelity = Fidelity::high) const {
    if (!spec_.budget_particle_steps) return true;
    const double reserve = std::max(answer_steps(values), r_.best.empty() ? 0.0 : answer_steps(r_.best));
    return r_.particle_steps_used + committed + steps_at(values, fitted_, seeds_.size(), fidelity) + reserve <=
           *spec_.budget_particle_steps;
  }
  std::string steps_budget_spent(const std::vector<double>& next) const {
    return fmt::format("the budget of {:.4g} particle-timesteps cannot pay for the next point ({:.4g} spent, {:.4g} "
                       "for the point and {:.4g} kept for the runs at the answer)",
                       *spec_.budget_particle_steps, r_.particle_steps_used, steps_at(next, fitted_, seeds_.size()),
                       std::max(answer_steps(next), r_.best.empty() ? 0.0 : answer_steps(r_.best)));
  }
  // The estimated particle-timesteps of an evaluation's new runs (a point's
  // runs are paid for in proportion when some were stored).
  double spent_by(const Evaluation& e) const {
    if (!cost_ || e.runs.empty() || e.new_runs == 0) return 0.0;
    double s = 0.0;
    for (const auto& run : e.runs) s += cost_(e.values, run.target, e.fidelity);
    return s * static_cast<double>(e.new_runs) / static_cast<double>(e.runs.size());
  }
  void pay(Evaluation& e) {
    e.particle_steps = spent_by(e);
    r_.runs_used += e.new_runs;
    if (e.fidelity == Fidelity::low) r_.low_fidelity_runs += e.new_runs;
    r_.particle_steps_used += e.particle_steps;
  }
  // Of the coded points, in order, those the particle-step budget pays for.
  std::vector<std::vector<double>> affordable(std::vector<std::vector<double>> coded,
                                              Fidelity fidelity = Fidelity::high) const {
    double committed = 0.0;
    std::size_t n = 0;
    for (; n < coded.size(); ++n) {
      const auto v = from_coded(spec_.free, coded[n]);
      if (!steps_allow(v, committed, fidelity)) break;
      committed += steps_at(v, fitted_, seeds_.size(), fidelity);
    }
    coded.resize(n);
    return coded;
  }
  void stop_for_steps(const std::vector<double>& next_coded) {
    r_.budget_exhausted = true;
    r_.stop_reason = steps_budget_spent(from_coded(spec_.free, next_coded));
  }

  void add(Evaluation e) {
    e.misfit = misfit_over(e, fitted_);
    pay(e);
    for (const auto& run : e.runs) {
      if (!run.ok) ++r_.failed_runs;
    }
    if (e.origin == "stored") r_.runs_reused += static_cast<int>(e.runs.size());
    // Only the design's own specimens give answers: a small specimen's
    // misfit teaches the surrogate, and is not the answer's.
    if (e.fidelity == Fidelity::high && std::isfinite(e.misfit) && (r_.best.empty() || e.misfit < r_.best_misfit)) {
      r_.best = e.values;
      r_.best_misfit = e.misfit;
      r_.best_runs = e.runs;
    }
    r_.history.push_back(std::move(e));
    rule_out_finalists();
  }

  void evaluate(const std::vector<std::vector<double>>& coded, const std::string& origin,
                Fidelity fidelity = Fidelity::high) {
    std::vector<std::vector<double>> values;
    for (const auto& c : coded) values.push_back(from_coded(spec_.free, c));
    for (auto& e : ev_.evaluate(values, fitted_, seeds_, origin, fidelity)) {
      add(std::move(e));
      const auto& h = r_.history.back();
      std::string vals;
      for (std::size_t i = 0; i < spec_.free.size(); ++i)
        vals += fmt::format("{}{}={:.4g}", i ? " " : "", spec_.free[i].key, h.values[i]);
      log(fmt::format("{:>4} runs  {:<13} {}  misfit {:.4f}{}  (best {:.4f})", r_.runs_used, origin, vals, h.misfit,
                      fidelity == Fidelity::low ? fmt::format(" on {} particles", spec_.low_fidelity_particles) : "",
                      r_.best.empty() ? kNaN : r_.best_misfit));
    }
  }

  // The coded points evaluated so far; with high_only, those on the
  // design's own specimens (the verified ones).
  std::vector<std::vector<double>> coded_points(bool high_only = false) const {
    std::vector<std::vector<double>> pts;
    for (const auto& e : r_.history)
      if (!high_only || e.fidelity == Fidelity::high) pts.push_back(to_coded(spec_.free, e.values));
    return pts;
  }

  // The trust region's centre: the best verified point, else (before the
  // first verification of a multi-fidelity search) the small specimens'
  // best point, else nothing.
  std::optional<std::vector<double>> anchor() const {
    if (!r_.best.empty()) return r_.best;
    const Evaluation* best = nullptr;
    for (const auto& e : r_.history)
      if (e.fidelity == Fidelity::low && std::isfinite(e.misfit) && (best == nullptr || e.misfit < best->misfit))
        best = &e;
    if (best == nullptr) return std::nullopt;
    return best->values;
  }

  int ok_points() const {
    return static_cast<int>(std::count_if(r_.history.begin(), r_.history.end(),
                                          [](const Evaluation& e) { return std::isfinite(e.misfit); }));
  }

  std::vector<std::vector<double>> grids() const {
    std::vector<std::vector<double>> g;
    for (int t : fitted_) g.push_back(strain_grid(spec_.targets[static_cast<std::size_t>(t)], final_strain_, spec_.grid_points));
    return g;
  }

  void surrogate_loop() {
    // 0. Points the caller knows to be informative.
    if (!o_.initial_points.empty() && searches_ == 1) {
      std::vector<std::vector<double>> coded;
      for (const auto& v : o_.initial_points)
        if (can_afford(static_cast<int>(coded.size()) + 1)) coded.push_back(to_coded(spec_.free, v));
      coded = affordable(std::move(coded));
      if (!coded.empty()) evaluate(coded, "given");
    }
    // 1. Space-filling points where the stored ones are too few: 2 (k + 1)
    // on the design's specimens, enough for a linear fit with spares; twice
    // as many on the small ones of a multi-fidelity search, enough for a
    // full quadratic with spares for k <= 3, since they cost a fraction.
    const int wanted = spec_.initial_samples > 0 ? spec_.initial_samples : (multi_fidelity() ? 4 : 2) * (k_ + 1);
    int missing = wanted - ok_points();
    if (missing > 0) {
      // On small specimens, at most half the points left: the other half
      // verifies on the design's.
      const int left = (search_budget() - r_.runs_used) / per_point_;
      missing = std::min(missing, multi_fidelity() ? left / 2 : left);
      auto lhs = latin_hypercube(std::max(missing, 1), k_, 0x5eed + static_cast<std::uint64_t>(k_));
      lhs.resize(static_cast<std::size_t>(std::max(missing, 0)));
      lhs = affordable(std::move(lhs), exploring());
      if (!lhs.empty()) evaluate(lhs, "space-filling", exploring());
    }
    // 2. Surrogate, optimise, verify, refit, in a trust region about the
    // best verified point (coded half-width `radius`): it grows when the
    // surrogate's predicted improvement is borne out by the DEM and shrinks
    // when it is not, so the search cannot chase the surrogate's
    // extrapolation into a corner.
    CurveSurrogate sur(spec_, fitted_, grids());
    int stall = 0;
    double radius = 0.5;
    std::mt19937_64 rng(0xca11b + static_cast<std::uint64_t>(searches_));
    while (!cancelled()) {
      if (!can_afford(1)) {
        r_.budget_exhausted = true;
        r_.stop_reason = fmt::format("the budget of {} runs is spent", spec_.budget_runs);
        break;
      }
      const auto centre = anchor();
      const auto best = centre ? to_coded(spec_.free, *centre) : std::vector<double>(spec_.free.size(), 0.0);
      if (!centre || !sur.fit(r_.history, best, radius)) {
        // On the design's specimens: the small ones had their share (at
        // most half the points), and where they failed, more of them would
        // not help.
        log("too few successful points for a surrogate: one more space-filling point");
        std::vector<std::vector<double>> cand = latin_hypercube(64, k_, rng());
        const auto next = farthest(cand, coded_points());
        if (!steps_allow(from_coded(spec_.free, next))) {
          stop_for_steps(next);
          break;
        }
        evaluate({next}, "space-filling");
        continue;
      }
      r_.surrogate = sur.description();
      std::vector<double> lower(static_cast<std::size_t>(k_)), upper(static_cast<std::size_t>(k_));
      for (int i = 0; i < k_; ++i) {
        lower[static_cast<std::size_t>(i)] = std::max(-1.0, best[static_cast<std::size_t>(i)] - radius);
        upper[static_cast<std::size_t>(i)] = std::min(1.0, best[static_cast<std::size_t>(i)] + radius);
      }
      std::vector<std::vector<double>> starts{best};
      const Minimum m =
          minimise_multistart([&](const std::vector<double>& x) { return sur.misfit(x); }, lower, upper, starts);
      if (!m.note.empty()) r_.notes.push_back("NLopt: " + m.note);
      std::vector<double> candidate = m.x;
      std::string origin = "surrogate";
      // Verified already means verified on the design's specimens: a small
      // specimen's point at the candidate is no verification.
      const auto taken = coded_points(true);
      double nearest = std::numeric_limits<double>::infinity();
      for (const auto& t : taken) nearest = std::min(nearest, coded_distance(candidate, t));
      if (nearest < 0.1 * radius) {
        // The surrogate's answer is (nearly) verified already: the search
        // has closed in, so halve the trust region and explore it (its point
        // farthest from the others), so that the next fit learns the shape
        // of the valley where the answer is.
        radius *= 0.5;
        for (int i = 0; i < k_; ++i) {
          lower[static_cast<std::size_t>(i)] = std::max(-1.0, best[static_cast<std::size_t>(i)] - radius);
          upper[static_cast<std::size_t>(i)] = std::min(1.0, best[static_cast<std::size_t>(i)] + radius);
        }
        std::uniform_real_distribution<double> u(0.0, 1.0);
        std::vector<std::vector<double>> cand(200, best);
        for (auto& c : cand)
          for (std::size_t i = 0; i < c.size(); ++i) c[i] = lower[i] + u(rng) * (upper[i] - lower[i]);
        candidate = farthest(cand, taken);
        origin = "exploration";
      }
      if (!steps_allow(from_coded(spec_.free, candidate))) {
        stop_for_steps(candidate);
        break;
      }
      // Before the first verification (multi-fidelity) nothing was verified
      // to improve on: the first sets the best, and the trust region stays.
      const bool first_verification = r_.best.empty();
      const double before = first_verification ? kNaN : r_.best_misfit;
      const double predicted = sur.misfit(candidate);
      const double predicted_at_best = sur.misfit(best);
      evaluate({candidate}, origin);
      const double got = r_.history.back().misfit;
      log(fmt::format("      surrogate predicted {:.4f}, DEM gave {:.4f}; trust radius {:.3f}", predicted, got, radius));
      const double promised = predicted_at_best - predicted;
      const double achieved = before - got;
      if (first_verification) {
        // The first verification sets the best (or, failed, counts as no
        // progress); the trust region stays.
        if (!std::isfinite(got) && ++stall >= spec_.patience) {
          r_.converged = true;
          r_.stop_reason = fmt::format("no verification succeeded in {} tries", spec_.patience);
          break;
        }
        continue;
      }
      if (origin == "surrogate") {
        if (std::isfinite(got) && promised > 0.0 && achieved >= 0.5 * promised && got < before)
          radius = std::min(1.0, 2.0 * radius);
        else if (!(std::isfinite(got) && got < before))
          radius *= 0.5;
      }
      // Progress is judged on the surrogate's own candidates: an exploration
      // point is there to teach the next fit, not to improve (it halves the
      // trust region, so explorations alone end the search through the
      // radius rule below).
      if (std::isfinite(got) && got < before * (1.0 - spec_.tolerance)) stall = 0;
      else if (origin == "surrogate") ++stall;
      if (stall >= spec_.patience) {
        r_.converged = true;
        r_.stop_reason = fmt::format("the verified misfit improved by less than {:g} % in {} verifications",
                                     100.0 * spec_.tolerance, spec_.patience);
        break;
      }
      if (radius < 0.02) {
        r_.converged = true;
        r_.stop_reason = "the trust region shrank below 0.02 (coded): no better point near the answer";
        break;
      }
    }
    if (cancelled() && r_.stop_reason.empty()) r_.stop_reason = "interrupted";
    if (sur.points() > 0 && r_.surrogate.empty()) r_.surrogate = sur.description();
  }

  void direct() {
    r_.surrogate = "none (direct mode: NLopt BOBYQA evaluates the DEM misfit itself)";
    const int max_eval = std::max(1, (search_budget() - r_.runs_used) / per_point_);
    std::vector<double> start(static_cast<std::size_t>(k_), 0.0);
    if (!o_.start.empty()) start = to_coded(spec_.free, o_.start);
    else if (!r_.best.empty()) start = to_coded(spec_.free, r_.best);
    int evaluations = 0;
    std::optional<std::vector<double>> unpaid;  // the point the particle-step budget could not pay for
    const Minimum m = minimise_local(
        [&](const std::vector<double>& x) {
          if (cancelled() || !can_afford(1) || evaluations >= max_eval)
            throw nlopt::forced_stop();
          if (!steps_allow(from_coded(spec_.free, x))) {
            unpaid = x;
            throw nlopt::forced_stop();
          }
          ++evaluations;
          evaluate({x}, "direct");
          return r_.history.back().misfit;
        },
        start, max_eval, 0.5, 1e-3);
    if (!m.note.empty() && m.note.find("forced stop") == std::string::npos) r_.notes.push_back("NLopt: " + m.note);
    r_.budget_exhausted = !can_afford(1) || evaluations >= max_eval || unpaid.has_value();
    r_.converged = !r_.budget_exhausted && !cancelled();
    r_.stop_reason = cancelled() ? "interrupted"
                     : unpaid    ? steps_budget_spent(from_coded(spec_.free, *unpaid))
                     : r_.budget_exhausted ? fmt::format("the budget of {} runs is spent", spec_.budget_runs)
                                           : "BOBYQA converged (relative step below 1e-3)";
  }

  void search() {
    ++searches_;
    r_.converged = false;
    r_.stop_reason.clear();
    if (spec_.mode == Mode::direct) direct();
    else surrogate_loop();
  }

  // After a search that converged: widens each bound the answer sits on
  // (bound_extension.hpp) and says whether the search should go on. It does
  // not when extend_bounds is off, the budget is spent, or every such bound
  // is already at its limit.
  bool widen_bounds_at_answer() {
    if (!spec_.extend_bounds || r_.best.empty() || cancelled() || !r_.converged || r_.budget_exhausted) return false;
    if (!can_afford(1) || !steps_allow(r_.best)) return false;
    const auto coded = to_coded(spec_.free, r_.best);
    bool widened = false;
    for (std::size_t i = 0; i < spec_.free.size(); ++i) {
      const auto ext = extend_bound(spec_.free[i], analysis::bound_side(coded[i]));
      if (!ext) continue;
      widened = true;
      r_.bound_extensions.push_back(*ext);
      const std::string note =
          fmt::format("{} = {:.4g} was on its {} bound: the bound moved from {:.4g} to {:.4g}{} and the search went on",
                      ext->key, r_.best[i], ext->side, ext->old_bound, ext->new_bound,
                      ext->at_limit ? (bound_limit(spec_.free[i], analysis::bound_side(coded[i])).physical
                                           ? " (its physical limit)"
                                           : " (its valid limit)")
                                    : "");
      r_.notes.push_back(note);
      log(note);
    }
    if (widened) r_.free = spec_.free;
    return widened;
  }

  // A point's misfit per packing: the overall misfit of each seed's runs,
  // their mean (as the diagnosis judges); NaN when a run failed.
  double mean_per_seed_misfit(const std::vector<TestRun>& runs) const {
    std::map<std::uint64_t, std::vector<TestMisfit>> by_seed;
    for (const auto& run : runs) {
      if (!run.ok) return kNaN;
      by_seed[run.seed].push_back(run.misfit);
    }
    double sum = 0.0;
    for (const auto& [seed, tests] : by_seed) {
      if (tests.size() != fitted_.size()) return kNaN;
      sum += overall_misfit(tests);
    }
    return by_seed.empty() ? kNaN : sum / static_cast<double>(by_seed.size());
  }

  // CalibrateOptions::finalists: the answer among the search's best and
  // the finalists evaluated at every design seed, chosen at the selection
  // seed by the mean misfit per packing over the design's seeds and it.
  void choose_among_finalists() {
    if (o_.finalists.empty() || cancelled()) return;
    struct Contender {
      std::vector<double> values;
      std::vector<TestRun> runs;  // at the design's seeds
      double misfit = kNaN;       // the search's, at the design's seeds
      std::string name;           // for the note
    };
    std::vector<Contender> contenders{{r_.best, r_.best_runs, r_.best_misfit, "the search's best"}};
    std::string beyond;
    for (std::size_t f = 0; f < o_.finalists.size(); ++f) {
      const auto& v = o_.finalists[f];
      if (std::any_of(contenders.begin(), contenders.end(), [&](const Contender& c) { return same_point(c.values, v); }))
        continue;
      const Evaluation* e = finalist_evaluation(v);
      if (!e || !std::isfinite(e->misfit)) continue;
      if (finalist_ruled_out(f)) {
        beyond += fmt::format("{}finalist {} {:.4f}", beyond.empty() ? "" : ", ", f + 1, mean_per_seed_misfit(e->runs));
        continue;
      }
      contenders.push_back({e->values, e->runs, e->misfit, fmt::format("finalist {}", f + 1)});
    }
    if (!beyond.empty()) {
      const std::string note = fmt::format(
          "not run at the selection seed, more than {:.4f} above the search's best {:.4f} (CalibrateOptions::"
          "finalist_margin): {}",
          o_.finalist_margin, mean_per_seed_misfit(r_.best_runs), beyond);
      r_.notes.push_back(note);
      log(note);
    }
    if (contenders.size() < 2) return;
    std::vector<std::vector<double>> points;
    double steps = 0.0;
    for (const auto& c : contenders) {
      points.push_back(c.values);
      steps += steps_at(c.values, fitted_, 1);
    }
    const int cost = static_cast<int>(points.size() * fitted_.size());
    if (r_.runs_used + cost + replicate_cost_ + holdout_cost_ > spec_.budget_runs ||
        r_.particle_steps_used + steps > spec_.budget_particle_steps.value_or(std::numeric_limits<double>::infinity())) {
      const std::string note =
          fmt::format("no budget left to choose among the search's best and {} finalist(s): the search's best is the answer",
                      points.size() - 1);
      r_.notes.push_back(note);
      log(note);
      return;
    }
    const std::uint64_t selection_seed = seeds_.back() + 2000;
    auto evs = ev_.evaluate(points, fitted_, {selection_seed}, "selection", Fidelity::high);
    // A contender whose selection run failed is out; the search's best
    // stays the answer when its own failed (nothing then judges it).
    std::size_t winner = 0;
    double winner_misfit = kNaN;
    bool best_failed = false;
    std::string scores;
    for (std::size_t i = 0; i < evs.size() && i < contenders.size(); ++i) {
      pay(evs[i]);
      std::vector<TestRun> both = contenders[i].runs;
      both.insert(both.end(), evs[i].runs.begin(), evs[i].runs.end());
      const double mean = mean_per_seed_misfit(both);
      scores += fmt::format("{}{} {:.4f}", i ? ", " : "", contenders[i].name, mean);
      if (i == 0) {
        best_failed = !std::isfinite(mean);
        winner_misfit = mean;
      } else if (!best_failed && std::isfinite(mean) && mean < winner_misfit) {
        winner = i;
        winner_misfit = mean;
      }
      evs[i].misfit = kNaN;  // another packing's: never a search point's
      r_.history.push_back(std::move(evs[i]));
    }
    const std::string note = fmt::format(
        "the answer chosen at the selection seed {} by the mean misfit per packing: {}; the answer: {}{}",
        selection_seed, scores, contenders[winner].name, best_failed ? " (its own selection run failed)" : "");
    r_.notes.push_back(note);
    log(note);
    if (winner == 0) return;
    r_.best = contenders[winner].values;
    r_.best_misfit = contenders[winner].misfit;
    r_.best_runs = contenders[winner].runs;
  }

  void finish() {
    if (r_.best.empty()) {
      const auto small = std::count_if(r_.history.begin(), r_.history.end(), [](const Evaluation& e) {
        return e.fidelity == Fidelity::low && std::isfinite(e.misfit);
      });
      r_.notes.push_back(small > 0 ? fmt::format("no point was verified on the design's specimens ({} on the small "
                                                 "ones only): no answer",
                                                 small)
                                   : std::string("no point was evaluated successfully: no answer"));
      if (r_.stop_reason.empty()) r_.stop_reason = "no successful run";
      return;
    }
    choose_among_finalists();
    // Replicate scatter at the answer: the same parameters with other seeds,
    // compared with the answer's own runs as if they were the recordings.
    const double budget_steps = spec_.budget_particle_steps.value_or(std::numeric_limits<double>::infinity());
    if (spec_.replicate_seeds > 0 && !cancelled() && r_.runs_used + replicate_cost_ <= spec_.budget_runs &&
        r_.particle_steps_used + steps_at(r_.best, fitted_, static_cast<std::size_t>(spec_.replicate_seeds)) <=
            budget_steps) {
      std::vector<std::uint64_t> rep;
      for (int i = 0; i < spec_.replicate_seeds; ++i) rep.push_back(seeds_.back() + 1000 + static_cast<std::uint64_t>(i));
      auto evs = ev_.evaluate({r_.best}, fitted_, rep, "replicate", Fidelity::high);
      if (!evs.empty()) {
        auto& e = evs.front();
        pay(e);
        std::vector<TestMisfit> between;
        for (const auto& rr : e.runs) {
          const auto mine = std::find_if(r_.best_runs.begin(), r_.best_runs.end(),
                                         [&](const TestRun& x) { return x.target == rr.target && x.ok; });
          if (!rr.ok || mine == r_.best_runs.end()) continue;
          Target as_target = spec_.targets[static_cast<std::size_t>(rr.target)];
          as_target.curve = rr.curve;
          as_target.responses = rr.responses;
          between.push_back(test_misfit(mine->curve, mine->responses, as_target, spec_));
        }
        if (!between.empty()) r_.replicate_scatter = overall_misfit(between);
        e.misfit = kNaN;
        r_.history.push_back(std::move(e));
      }
    } else if (spec_.replicate_seeds > 0) {
      r_.notes.push_back("no budget left for the replicate runs: the valley uses the best misfit alone");
    }
    // Held-out tests at the answer.
    if (!holdout_.empty() && !cancelled() && r_.runs_used + holdout_cost_ <= spec_.budget_runs &&
        r_.particle_steps_used + steps_at(r_.best, holdout_, seeds_.size()) <= budget_steps) {
      auto evs = ev_.evaluate({r_.best}, holdout_, seeds_, "held-out", Fidelity::high);
      if (!evs.empty()) {
        auto& e = evs.front();
        pay(e);
        const double m = misfit_over(e, holdout_);
        if (std::isfinite(m)) r_.holdout_misfit = m;
        for (const auto& run : e.runs) r_.best_runs.push_back(run);
        e.misfit = kNaN;
        r_.history.push_back(std::move(e));
      }
    }
    // An answer on a bound is not a minimum of the misfit, only the best
    // the bounds allow: list it and say why the bound stayed.
    r_.on_bound = keys_on_bound(spec_.free, r_.best);
    const auto coded_best = to_coded(spec_.free, r_.best);
    for (std::size_t i = 0; i < spec_.free.size(); ++i) {
      const auto side = analysis::bound_side(coded_best[i]);
      if (side == analysis::BoundSide::none) continue;
      const BoundLimit limit = bound_limit(spec_.free[i], side);
      FreeParameter probe = spec_.free[i];
      const bool at_limit = !extend_bound(probe, side).has_value();
      const std::string why =
          at_limit ? fmt::format("the bound is at its {} limit {:.4g}, so it stays", limit.physical ? "physical" : "valid",
                                 limit.value)
          : !spec_.extend_bounds ? std::string("extend_bounds = false; widen the bound if the value is physical")
          : r_.budget_exhausted || !can_afford(1) || !steps_allow(r_.best)
              ? std::string("the budget ended before it could be widened")
              : std::string("the search ended before it could be widened");
      r_.notes.push_back(fmt::format("{} = {:.4g} is on its {} bound: the fit may improve beyond it ({})", spec_.free[i].key,
                                     r_.best[i], side == analysis::BoundSide::upper ? "upper" : "lower", why));
    }
    if (spec_.mode == Mode::surrogate) valley();
    if (r_.runs_used >= spec_.budget_runs) r_.budget_exhausted = true;
  }

  void valley() {
    CurveSurrogate sur(spec_, fitted_, grids());
    if (!sur.fit(r_.history)) return;
    Valley& v = r_.valley;
    const double s = std::max(r_.replicate_scatter, 0.0);
    // Near-equivalent: excess misfit over the best within the replicate
    // scatter (without replicates, within 10 % of the best).
    // The surrogate's own minimum is the reference (the best verified misfit
    // is the luckiest of noisy evaluations); near-equivalent sets are those
    // whose predicted misfit exceeds it by less than the replicate scatter
    // (in quadrature), or by 10 % of the best without replicates.
    const auto best = to_coded(spec_.free, r_.best);
    const double floor = std::min(r_.best_misfit, sur.misfit(best));
    const Minimum sm = minimise_multistart([&](const std::vector<double>& x) { return sur.misfit(x); },
                                           std::vector<double>(static_cast<std::size_t>(k_), -1.0),
                                           std::vector<double>(static_cast<std::size_t>(k_), 1.0),
                                           {to_coded(spec_.free, r_.best)});
    const double reference = std::min(floor, sm.value);
    const double excess = r_.replicate_scatter >= 0.0 ? s : 0.1 * r_.best_misfit;
    // And by the surrogate's own error where it matters: the RMS difference
    // between predicted and verified misfit at the 5 verified points
    // nearest the best (a difference the evidence cannot resolve either).
    std::vector<std::pair<double, double>> near;  // (distance, error)
    for (const auto& e : r_.history)
      if (e.fidelity == Fidelity::high && std::isfinite(e.misfit)) {
        const auto x = to_coded(spec_.free, e.values);
        near.push_back({coded_distance(x, best), sur.misfit(x) - e.misfit});
      }
    std::sort(near.begin(), near.end());
    double err2 = 0.0;
    const std::size_t n_near = std::min<std::size_t>(5, near.size());
    for (std::size_t i = 0; i < n_near; ++i) err2 += near[i].second * near[i].second;
    if (n_near > 0) err2 /= static_cast<double>(n_near);
    v.surrogate_error = std::sqrt(err2);
    v.threshold = std::sqrt(reference * reference + excess * excess + err2);
    // Each parameter's range in the valley from its profile: the surrogate
    // misfit minimised over the other parameters with this one held at each
    // of 41 values across its bounds (a narrow valley that random sampling
    // of the whole box would miss is followed exactly).
    const auto f = [&](const std::vector<double>& x) { return sur.misfit(x); };
    std::vector<double> lo_c(best), hi_c(best);
    std::vector<std::vector<double>> inside;
    for (int j = 0; j < k_; ++j) {
      for (int g = 0; g <= 40; ++g) {
        const double t = -1.0 + 2.0 * g / 40.0;
        std::vector<double> x = best;
        x[static_cast<std::size_t>(j)] = t;
        double value = f(x);
        if (k_ > 1) {
          std::vector<double> rest, lower, upper;
          for (int i = 0; i < k_; ++i)
            if (i != j) rest.push_back(best[static_cast<std::size_t>(i)]), lower.push_back(-1.0), upper.push_back(1.0);
          const auto full = [&](const std::vector<double>& y) {
            std::vector<double> z(static_cast<std::size_t>(k_));
            for (int i = 0, m = 0; i < k_; ++i) z[static_cast<std::size_t>(i)] = i == j ? t : y[static_cast<std::size_t>(m++)];
            return z;
          };
          const Minimum m = minimise_multistart([&](const std::vector<double>& y) { return f(full(y)); }, lower, upper,
                                                {rest}, 0, 300);
          if (m.value < value) value = m.value, x = full(m.x);
        }
        if (value <= v.threshold) {
          lo_c[static_cast<std::size_t>(j)] = std::min(lo_c[static_cast<std::size_t>(j)], t);
          hi_c[static_cast<std::size_t>(j)] = std::max(hi_c[static_cast<std::size_t>(j)], t);
          inside.push_back(x);
        }
      }
    }
    // Samples of the valley for its correlations and figure: uniform in the
    // box the profiles span, kept where the misfit is within the threshold.
    std::mt19937_64 rng(0x7a11e1);
    std::uniform_real_distribution<double> u(0.0, 1.0);
    for (int i = 0; i < 20000; ++i) {
      std::vector<double> x(static_cast<std::size_t>(k_));
      for (int j = 0; j < k_; ++j) {
        const auto jj = static_cast<std::size_t>(j);
        x[jj] = lo_c[jj] + u(rng) * (hi_c[jj] - lo_c[jj]);
      }
      if (f(x) <= v.threshold) inside.push_back(std::move(x));
    }
    v.samples = static_cast<int>(inside.size());
    v.lower.assign(static_cast<std::size_t>(k_), std::numeric_limits<double>::infinity());
    v.upper.assign(static_cast<std::size_t>(k_), -std::numeric_limits<double>::infinity());
    Eigen::MatrixXd X(static_cast<Eigen::Index>(inside.size()), k_);
    for (std::size_t i = 0; i < inside.size(); ++i) {
      const auto val = from_coded(spec_.free, inside[i]);
      for (int j = 0; j < k_; ++j) {
        X(static_cast<Eigen::Index>(i), j) = inside[i][static_cast<std::size_t>(j)];
        v.lower[static_cast<std::size_t>(j)] = std::min(v.lower[static_cast<std::size_t>(j)], val[static_cast<std::size_t>(j)]);
        v.upper[static_cast<std::size_t>(j)] = std::max(v.upper[static_cast<std::size_t>(j)], val[static_cast<std::size_t>(j)]);
      }
      if (v.points.size() < 400) v.points.push_back(val);
    }
    const Eigen::RowVectorXd mean = X.colwise().mean();
    const Eigen::MatrixXd C = (X.rowwise() - mean).transpose() * (X.rowwise() - mean) /
                              std::max<double>(1.0, static_cast<double>(X.rows() - 1));
    v.correlation.assign(static_cast<std::size_t>(k_), std::vector<double>(static_cast<std::size_t>(k_), 0.0));
    for (int i = 0; i < k_; ++i)
      for (int j = 0; j < k_; ++j) {
        const double d = std::sqrt(C(i, i) * C(j, j));
        v.correlation[static_cast<std::size_t>(i)][static_cast<std::size_t>(j)] = d > 0.0 ? C(i, j) / d : (i == j ? 1.0 : 0.0);
      }
    v.identified.resize(static_cast<std::size_t>(k_));
    for (int j = 0; j < k_; ++j) {
      const auto lo = to_coded(spec_.free, v.lower), hi = to_coded(spec_.free, v.upper);
      v.identified[static_cast<std::size_t>(j)] = (hi[static_cast<std::size_t>(j)] - lo[static_cast<std::size_t>(j)]) / 2.0 <= 0.25;
    }
    for (int i = 0; i < k_; ++i)
      for (int j = i + 1; j < k_; ++j) {
        const double c = v.correlation[static_cast<std::size_t>(i)][static_cast<std::size_t>(j)];
        if (std::abs(c) >= 0.6 && (!v.identified[static_cast<std::size_t>(i)] || !v.identified[static_cast<std::size_t>(j)]))
          v.combinations.push_back(fmt::format(
              "{} and {} trade off (r = {:+.2f}): near-equivalent fits {} one {} the other", spec_.free[static_cast<std::size_t>(i)].key,
              spec_.free[static_cast<std::size_t>(j)].key, c, c < 0 ? "lower" : "raise", c < 0 ? "as they raise" : "with"));
      }
    for (int j = 0; j < k_; ++j)
      if (!v.identified[static_cast<std::size_t>(j)] &&
          std::none_of(v.combinations.begin(), v.combinations.end(),
                       [&](const std::string& s) { return s.find(spec_.free[static_cast<std::size_t>(j)].key) != std::string::npos; }))
        v.combinations.push_back(spec_.free[static_cast<std::size_t>(j)].key +
                                 " is poorly determined: the recordings hardly constrain it over its range");
  }

 public:
  double final_strain_ = 0.15;

 private:
  CalibrationSpec spec_;  // its own copy: extend_bounds widens the free bounds
  const std::vector<std::uint64_t>& seeds_;
  Evaluator& ev_;
  const CalibrateOptions& o_;
  int k_;
  std::vector<int> fitted_, holdout_;
  int per_point_ = 1, replicate_cost_ = 0, holdout_cost_ = 0;
  std::vector<bool> finalist_out_;  // rule_out_finalists()
  RunParticleSteps cost_;
  int searches_ = 0;  // searches begun: the first, then one after each widening
  CalibrationResult r_;
};

}  // namespace

CalibrationResult calibrate(const CalibrationSpec& spec, const std::vector<std::uint64_t>& seeds, Evaluator& evaluator,
                            const CalibrateOptions& options) {
  if (spec.free.empty()) throw engine::InputError("calibration: no free parameter");
  if (seeds.empty()) throw engine::InputError("calibration: no seed");
  Loop loop(spec, seeds, evaluator, options);
  loop.final_strain_ = options.final_axial_strain;
  return loop.run();
}

}  // namespace triaxcal::study::calibration
