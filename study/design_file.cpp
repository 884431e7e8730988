// Reading and validating design files (study/design.hpp). The [factors]
// tables are read in design_factors.cpp, points and runs expanded in
// design_points.cpp, run identities hashed in run_key.cpp.
//
// What a design accepts, beyond the format in design.hpp:
// - [study] name: non-empty, letters, digits, '-' and '_' (it names the
//   study in the database and on disk); kind: one of kKindNames; seeds: a
//   non-empty list of distinct integers within run.seed's range;
//   confining_pressures_kPa: a non-empty list of distinct positive numbers
//   within test.confining_pressure_kPa's range; pairs (pairwise only): 2-key
//   lists naming factors, no self pair, no pair twice in either order;
//   samples (lhs only, required there): an integer >= 2; max_runs: an
//   integer >= 1, checked against the plan as soon as the file is read.
// - [base.*]: a spec read by spec_from_toml under the prefix "base.", so the
//   same keys, checks and messages as `triaxcal simulate`; it may not set
//   test.confining_pressure_kPa or run.seed (the [study] lists set them).
// - [factors."KEY"]: KEY a numeric parameter-table key, other than the two
//   the [study] lists set and run.threads (which changes no result). The
//   nested spelling [factors.material.sliding_friction] is accepted too; two
//   spellings of one key are rejected as a duplicate factor. Levels are
//   either `levels = [...]` (at least two, distinct; sorted ascending here)
//   or `min`, `max`, `count` (evenly spaced, both ends included; count >= 2).
//   lhs factors take `min`, `max` (or levels, whose ends are the bounds).
//   Integer keys take TOML integers only, as in spec files. Factor::base is
//   the base spec's value: the oat centre (a level equal to it is not run
//   twice), whether [base.*] sets it or it is the table default.
// - any other top-level table ([calibration], [diagnosis], [report], ...) is
//   kept in Design::extra for the verb that reads it; a top-level name one
//   or two edits away from study/base/factors is taken for a misspelling.
//
// Every error is an engine::InputError of one line, "FILE:LINE: KEY: reason".
#include <algorithm>
#include <array>
#include <cctype>
#include <cerrno>
#include <cstring>
#include <fstream>
#include <limits>
#include <optional>
#include <set>
#include <sstream>

#include <fmt/core.h>

#include "engine/core/errors.hpp"
#include "engine/params/parameter_table.hpp"
#include "engine/protocol/spec_access.hpp"
#include "study/design.hpp"
#include "study/design_reader.hpp"
#include "study/spec_file.hpp"

namespace triaxcal::study {

namespace {

using namespace detail;
using engine::InputError;

constexpr std::array<std::string_view, 6> kKindNames = {"oat", "pairwise",  "factorial",
                                                        "lhs", "calibrate", "diagnose"};
constexpr std::array<std::string_view, 7> kStudyKeys = {
    "name", "kind", "seeds", "confining_pressures_kPa", "pairs", "samples", "max_runs"};
constexpr std::array<std::string_view, 3> kTopLevel = {"study", "base", "factors"};

class DesignReader {
 public:
  explicit DesignReader(const std::string& source) : where_(source) {}

  Design read(const toml::table& root, Design d) {
    for (const auto& [name, node] : root) read_top_level(name.str(), node, d);

    const toml::node* study = root.get("study");
    if (study == nullptr)
      fail({},
           "[study] is missing: a design needs [study] with name, kind, seeds and "
           "confining_pressures_kPa");
    read_study(*study, d);

    const toml::node* base = root.get("base");
    if (base == nullptr)
      fail({},
           "[base] is missing: a design needs a base spec, at least [base.specimen] with "
           "psd = [[diameter_mm, fraction_passing], ...]");
    if (!base->is_table()) fail(base->source(), "base must be a table of spec sections [base.material], ...");
    d.base =
        spec_from_toml(*base->as_table(), where_.source(),
                       {"base.",
                        {{std::string(kPressureKey), "the design's [study] confining_pressures_kPa sets it"},
                         {std::string(kSeedKey), "the design's [study] seeds set it"}}});
    // The base spec stands for the first run of the lists.
    engine::set_parameter(d.base, kPressureKey, d.confining_pressures_kPa.front());
    engine::set_parameter(d.base, kSeedKey, static_cast<double>(d.seeds.front()));

    d.factors = read_factors(root.get("factors"), d, where_);
    check_kind_needs(*study, d);
    check_pairs(d);

    check_max_runs(d);
    return d;
  }

 private:
  void read_top_level(std::string_view name, const toml::node& node, Design& d) {
    if (std::find(kTopLevel.begin(), kTopLevel.end(), name) != kTopLevel.end()) {
      if (!node.is_table())
        fail(node.source(), fmt::format("{} must be a table [{}], not {}", name, name, type_phrase(node)));
      return;
    }
    if (!node.is_table())
      fail(node.source(), fmt::format("{} is outside any section; [study] keys belong under [study]", name));
    for (const auto known : kTopLevel)
      if (edit_distance(name, known) <= 2)
        fail(node.source(), fmt::format("unknown section [{}] (did you mean [{}]?)", name, known));
    d.extra.insert(name, *node.as_table());
  }

  // ---- [study] -------------------------------------------------------------
  void read_study(const toml::node& node, Design& d) {
    const toml::table& study = *node.as_table();
    for (const auto& [key, value] : study)
      if (std::find(kStudyKeys.begin(), kStudyKeys.end(), key.str()) == kStudyKeys.end())
        fail(value.source(),
             fmt::format("study.{}: unknown key {}", key.str(), suggestion(key.str(), kStudyKeys)));

    // name
    const toml::node* name = required(study, node, "name", "a name, e.g. name = \"fujian-oat\"");
    const auto* name_s = name->as_string();
    if (name_s == nullptr) fail(name->source(), "study.name must be a string, not " + type_phrase(*name));
    d.name = name_s->get();
    if (d.name.empty()) fail(name->source(), "study.name is empty");
    for (const char c : d.name)
      if (!(std::isalnum(static_cast<unsigned char>(c)) || c == '-' || c == '_'))
        fail(name->source(), fmt::format("study.name = \"{}\": use letters, digits, '-' and '_' only "
                                         "(the name labels the study in the database)",
                                         d.name));

    // kind
    const toml::node* kind = required(study, node, "kind", "a kind (one of " + list_of(kKindNames) + ")");
    const auto* kind_s = kind->as_string();
    if (kind_s == nullptr) fail(kind->source(), "study.kind must be a string, not " + type_phrase(*kind));
    const auto k = std::find(kKindNames.begin(), kKindNames.end(), kind_s->get());
    if (k == kKindNames.end())
      fail(kind->source(), fmt::format("study.kind: unknown kind \"{}\" {}", kind_s->get(),
                                       suggestion(kind_s->get(), kKindNames)));
    d.kind = static_cast<DesignKind>(k - kKindNames.begin());

    read_seeds(*required(study, node, "seeds", "the replicate seeds, e.g. seeds = [1, 2]"), d);
    // Calibration and diagnosis designs take their pressures from the
    // recordings or targets of [calibration]; a list given here is kept.
    const bool targets_give_pressures = d.kind == DesignKind::calibrate || d.kind == DesignKind::diagnose;
    if (targets_give_pressures && study.get("confining_pressures_kPa") == nullptr)
      d.confining_pressures_kPa = {engine::default_of(kPressureKey)};
    else
      read_pressures(*required(study, node, "confining_pressures_kPa",
                               "the confining pressures, e.g. confining_pressures_kPa = [100.0]"),
                     d);

    if (const toml::node* pairs = study.get("pairs")) {
      if (d.kind != DesignKind::pairwise)
        fail(pairs->source(),
             fmt::format("study.pairs applies to kind = \"pairwise\" only, not \"{}\"", to_string(d.kind)));
      read_pairs(*pairs, d);
    }
    if (const toml::node* samples = study.get("samples")) {
      if (d.kind != DesignKind::lhs)
        fail(samples->source(),
             fmt::format("study.samples applies to kind = \"lhs\" only, not \"{}\"", to_string(d.kind)));
      const auto* i = samples->as_integer();
      if (i == nullptr || i->get() < 2 || i->get() > std::numeric_limits<int>::max())
        fail(samples->source(),
             "study.samples must be an integer of at least 2 (the Latin hypercube's points)");
      d.samples = static_cast<int>(i->get());
    } else if (d.kind == DesignKind::lhs) {
      fail(node.source(),
           "study.samples is missing: kind = \"lhs\" needs the number of points, e.g. samples = 40");
    }
    if (const toml::node* max_runs = study.get("max_runs")) {
      const auto* i = max_runs->as_integer();
      if (i == nullptr || i->get() < 1)
        fail(max_runs->source(), "study.max_runs must be a positive integer (the largest plan to accept)");
      d.max_runs = i->get();
      d.max_runs_line = static_cast<int>(max_runs->source().begin.line);
    }
  }

  const toml::node* required(const toml::table& t, const toml::node& where, std::string_view key,
                             const std::string& what) const {
    const toml::node* n = t.get(key);
    if (n == nullptr) fail(where.source(), fmt::format("study.{} is missing: give {}", key, what));
    return n;
  }

  const toml::array& non_empty_array(const toml::node& n, std::string_view key, std::string_view of) const {
    const auto* a = n.as_array();
    if (a == nullptr)
      fail(n.source(), fmt::format("study.{} must be a list of {}, not {}", key, of, type_phrase(n)));
    if (a->empty()) fail(n.source(), fmt::format("study.{} is empty: give at least one", key));
    return *a;
  }

  void read_seeds(const toml::node& n, Design& d) const {
    const auto& info = engine::parameter(kSeedKey);
    for (const auto& s : non_empty_array(n, "seeds", "integers")) {
      const auto& where = located(s, n);
      const auto* i = s.as_integer();
      if (i == nullptr) fail(where, "study.seeds: " + value_text(s) + " must be an integer");
      if (i->get() < 0) fail(where, fmt::format("study.seeds: seed {} is negative", i->get()));
      checked(where, "study.seeds", [&] { engine::check_in_range(info, static_cast<double>(i->get())); });
      const auto seed = static_cast<std::uint64_t>(i->get());
      if (std::find(d.seeds.begin(), d.seeds.end(), seed) != d.seeds.end())
        fail(where, fmt::format("study.seeds: seed {} appears twice (each seed is one replicate)", seed));
      d.seeds.push_back(seed);
    }
  }

  void read_pressures(const toml::node& n, Design& d) const {
    const auto& info = engine::parameter(kPressureKey);
    for (const auto& p : non_empty_array(n, "confining_pressures_kPa", "numbers in kPa")) {
      const auto& where = located(p, n);
      const auto v = number_of(p);
      if (!v) fail(where, "study.confining_pressures_kPa: " + value_text(p) + " must be a number in kPa");
      if (!(*v > 0.0)) fail(where, fmt::format("study.confining_pressures_kPa: {} kPa is not positive", *v));
      checked(where, "study.confining_pressures_kPa", [&] { engine::check_in_range(info, *v); });
      if (std::find(d.confining_pressures_kPa.begin(), d.confining_pressures_kPa.end(), *v) !=
          d.confining_pressures_kPa.end())
        fail(where, fmt::format("study.confining_pressures_kPa: {} kPa appears twice", *v));
      d.confining_pressures_kPa.push_back(*v);
    }
  }

  void read_pairs(const toml::node& n, Design& d) {
    for (const auto& p : non_empty_array(n, "pairs", "[key, key] pairs")) {
      const auto& where = located(p, n);
      const auto* pair = p.as_array();
      const auto* a = pair && pair->size() == 2 ? pair->get(0)->as_string() : nullptr;
      const auto* b = pair && pair->size() == 2 ? pair->get(1)->as_string() : nullptr;
      if (a == nullptr || b == nullptr)
        fail(where,
             "study.pairs: each pair must be two factor keys, e.g. "
             "[\"material.sliding_friction\", \"material.rolling_friction\"]");
      d.pairs.emplace_back(a->get(), b->get());
      pair_lines_.push_back(where);
    }
  }

  // ---- checks across sections ----------------------------------------------
  void check_kind_needs(const toml::node& study, const Design& d) const {
    const bool planned = d.kind != DesignKind::calibrate && d.kind != DesignKind::diagnose;
    const std::size_t needed = d.kind == DesignKind::pairwise ? 2 : 1;
    if (planned && d.factors.size() < needed)
      fail(study.source(),
           fmt::format("kind = \"{}\" needs at least {} factor{}: add [factors.\"KEY\"] tables with levels",
                       to_string(d.kind), needed, needed > 1 ? "s" : ""));
  }

  void check_pairs(const Design& d) const {
    std::set<std::pair<std::string, std::string>> seen;
    for (std::size_t i = 0; i < d.pairs.size(); ++i) {
      const auto& [a, b] = d.pairs[i];
      const auto& where = pair_lines_[i];
      for (const auto& key : {a, b})
        if (std::none_of(d.factors.begin(), d.factors.end(), [&](const Factor& f) { return f.key == key; })) {
          std::vector<std::string> keys;
          for (const auto& f : d.factors) keys.push_back(f.key);
          fail(where,
               fmt::format("study.pairs: {} is not a factor of this design {}", key, suggestion(key, keys)));
        }
      if (a == b) fail(where, fmt::format("study.pairs: [{}, {}] pairs a factor with itself", a, b));
      if (!seen.insert(std::minmax(a, b)).second)
        fail(where, fmt::format("study.pairs: the pair {} and {} is listed twice", a, b));
    }
  }

  // ---- messages --------------------------------------------------------------
  [[noreturn]] void fail(const toml::source_region& r, const std::string& message) const {
    where_.fail(r, message);
  }

  template <typename Check>
  void checked(const toml::source_region& r, const std::string& key, Check check) const {
    where_.checked(r, key, check);
  }

  Locator where_;
  std::vector<toml::source_region> pair_lines_;  // where each of Design::pairs was given
};

}  // namespace

std::string to_string(DesignKind k) { return std::string(kKindNames[static_cast<std::size_t>(k)]); }

Design design_from_text(const std::string& text, const std::string& source_name) {
  Design d;
  d.path = source_name;
  d.text = text;
  return DesignReader(source_name).read(parse_toml_text(text, source_name), std::move(d));
}

Design read_design_file(const std::string& path) {
  std::ifstream in(path, std::ios::binary);
  if (!in) throw InputError(path + ": cannot open the design file (" + std::strerror(errno) + ")");
  std::ostringstream text;
  text << in.rdbuf();
  if (in.bad()) throw InputError(path + ": cannot read the design file");
  return design_from_text(text.str(), path);
}

}  // namespace triaxcal::study
