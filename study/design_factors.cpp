// Reading the [factors] tables of a design file (study/design.hpp; what is
// accepted is listed at the top of design_file.cpp).
#include <algorithm>
#include <array>
#include <cmath>
#include <map>

#include "engine/params/parameter_table.hpp"
#include "engine/protocol/spec_access.hpp"
#include "study/design_reader.hpp"

namespace triaxcal::study::detail {
namespace {

using engine::ParameterInfo;
using engine::ParameterKind;

constexpr std::array<std::string_view, 4> kFactorKeys = {"levels", "min", "max", "count"};
constexpr std::string_view kThreadsKey = "run.threads";

// Levels from min/max/count are rounded to this many significant digits, so
// that min = 0.1, max = 0.5, count = 5 gives 0.2 and 0.3, not
// 0.30000000000000004 (the levels are stored, shown and hashed as typed).
constexpr int kLinspaceDigits = 12;
// More levels than this on one factor is a typo, not a DEM plan.
constexpr std::int64_t kMaxLevelCount = 1000;

std::string number_text(double x) { return fmt::format("{}", x); }

double round_to_digits(double x, int digits) { return std::stod(fmt::format("{:.{}g}", x, digits)); }

std::vector<std::string> numeric_keys() {
  std::vector<std::string> keys;
  for (const auto& p : engine::parameter_table())
    if (p.numeric()) keys.emplace_back(p.key);
  return keys;
}

bool is_section(std::string_view name) {
  for (const auto& p : engine::parameter_table())
    if (p.key.substr(0, p.key.find('.')) == name) return true;
  return false;
}

// One [factors.*] table as found, before its levels are read.
struct FactorEntry {
  std::string key;    // the parameter-table key
  std::string shown;  // as spelt in the file, for messages
  const toml::node* node;
};

class FactorReader {
 public:
  FactorReader(const Design& d, const Locator& where) : d_(d), where_(where) {}

  std::vector<Factor> read(const toml::node* node) const {
    std::vector<Factor> factors;
    if (node == nullptr) return factors;  // the caller says whether the kind needs factors
    if (!node->is_table())
      where_.fail(node->source(),
                  "factors must be a table of [factors.\"KEY\"] tables, not " + type_phrase(*node));
    std::vector<FactorEntry> entries;
    collect_factors(*node->as_table(), "", entries);
    // toml++ iterates tables in key order; the design keeps the file's order.
    std::stable_sort(entries.begin(), entries.end(), [](const FactorEntry& a, const FactorEntry& b) {
      const auto& x = a.node->source().begin;
      const auto& y = b.node->source().begin;
      return x.line != y.line ? x.line < y.line : x.column < y.column;
    });
    std::map<std::string, const FactorEntry*> seen;
    for (const auto& e : entries) {
      if (const auto it = seen.find(e.key); it != seen.end())
        where_.fail(
            e.node->source(),
            fmt::format("{}: duplicate factor: {} is already a factor at line {} ({}); one factor per key",
                        e.shown, e.key, it->second->node->source().begin.line, it->second->shown));
      seen.emplace(e.key, &e);
      factors.push_back(read_factor(e));
    }
    return factors;
  }

 private:
  // Accepts factors."material.x" (one quoted key) and factors.material.x
  // (nested tables); anything that is neither names an unknown key.
  void collect_factors(const toml::table& t, const std::string& prefix, std::vector<FactorEntry>& out) const {
    for (const auto& [name, node] : t) {
      const std::string full = prefix + std::string(name.str());
      const std::string shown =
          prefix.empty() ? fmt::format("factors.\"{}\"", full) : fmt::format("factors.{}", full);
      if (engine::find_parameter(full)) {
        out.push_back({full, shown, &node});
        continue;
      }
      if (prefix.empty() && is_section(full) && node.is_table()) {
        for (const auto f : kFactorKeys)
          if (node.as_table()->contains(f))
            where_.fail(node.source(),
                        fmt::format("factors.{} is a section, not a parameter key: name the key, "
                                    "e.g. [factors.\"{}.KEY\"]",
                                    full, full));
        collect_factors(*node.as_table(), full + ".", out);
        continue;
      }
      where_.fail(node.source(),
                  fmt::format("{}: unknown factor key {} {}", shown, full, suggestion(full, numeric_keys())));
    }
  }

  Factor read_factor(const FactorEntry& e) const {
    const ParameterInfo& info = engine::parameter(e.key);
    const auto& where = e.node->source();
    if (info.kind == ParameterKind::choice)
      where_.fail(where,
                  fmt::format("{}: {} is a choice (one of {}), not a number; a factor takes a numeric key "
                              "(set the choice in [base.{}])",
                              e.shown, e.key, list_of(info.choices), e.key.substr(0, e.key.find('.'))));
    if (info.kind == ParameterKind::table)
      where_.fail(where, fmt::format("{}: {} is a table, not a number; a factor takes a numeric key", e.shown,
                                     e.key));
    if (e.key == kPressureKey)
      where_.fail(where,
                  fmt::format("{}: the confining pressure is not a factor: [study] confining_pressures_kPa "
                              "lists the pressures every point runs at",
                              e.shown));
    if (e.key == kSeedKey)
      where_.fail(where,
                  fmt::format("{}: the seed is not a factor: [study] seeds lists the replicates", e.shown));
    if (e.key == kThreadsKey)
      where_.fail(where,
                  fmt::format("{}: run.threads changes no result (results are identical for any count); "
                              "it cannot be a factor",
                              e.shown));
    const auto* t = e.node->as_table();
    if (t == nullptr)
      where_.fail(where, fmt::format("{} must be a table with levels = [...] or min, max, count, not {}",
                                     e.shown, type_phrase(*e.node)));
    for (const auto& [k, v] : *t)
      if (std::find(kFactorKeys.begin(), kFactorKeys.end(), k.str()) == kFactorKeys.end())
        where_.fail(v.source(),
                    fmt::format("{}.{}: unknown key {}", e.shown, k.str(), suggestion(k.str(), kFactorKeys)));

    Factor f;
    f.key = e.key;
    f.base = engine::get_parameter(d_.base, e.key);
    const toml::node* levels = t->get("levels");
    const toml::node* min = t->get("min");
    const toml::node* max = t->get("max");
    const toml::node* count = t->get("count");
    const bool bounds_only = d_.kind == DesignKind::lhs;  // lhs: the levels are the bounds
    const bool count_optional = d_.kind == DesignKind::calibrate || d_.kind == DesignKind::diagnose;

    if (levels != nullptr) {
      if (min || max || count)
        where_.fail(where, fmt::format("{}: give either levels = [...] or min, max{}, not both", e.shown,
                                       bounds_only ? "" : ", count"));
      f.levels = read_levels(*levels, e, info);
      if (bounds_only) f.levels = {f.levels.front(), f.levels.back()};
      return f;
    }
    if (min == nullptr || max == nullptr)
      where_.fail(where, fmt::format("{}: give levels = [...] or min = ..., max = ...{}", e.shown,
                                     bounds_only || count_optional ? "" : ", count = ..."));
    const double lo = read_number(*min, e.shown + ".min", info);
    const double hi = read_number(*max, e.shown + ".max", info);
    if (!(lo < hi))
      where_.fail(max->source(), fmt::format("{}: max = {} is not above min = {}", e.shown, hi, lo));
    if (bounds_only) {
      if (count != nullptr)
        where_.fail(count->source(),
                    fmt::format("{}.count: an lhs factor takes min and max only ([study] samples "
                                "sets the number of points)",
                                e.shown));
      f.levels = {lo, hi};
      return f;
    }
    if (count == nullptr) {
      if (count_optional) {
        f.levels = {lo, hi};
        return f;
      }
      where_.fail(where,
                  fmt::format("{}: count is missing: min and max need the number of levels, e.g. count = 3",
                              e.shown));
    }
    const auto* n = count->as_integer();
    if (n == nullptr || n->get() < 2 || n->get() > kMaxLevelCount)
      where_.fail(count->source(),
                  fmt::format("{}.count must be an integer from 2 to {} (the number of levels)", e.shown,
                              kMaxLevelCount));
    const auto steps = static_cast<double>(n->get() - 1);
    for (std::int64_t i = 0; i < n->get(); ++i) {
      const double v =
          i + 1 == n->get() ? hi : round_to_digits(lo + (hi - lo) * (i / steps), kLinspaceDigits);
      if (info.kind == ParameterKind::integer && std::floor(v) != v)
        where_.fail(
            count->source(),
            fmt::format("{}: min = {}, max = {}, count = {} give the level {}, but {} takes whole numbers "
                        "(choose count so that (max - min) / (count - 1) is whole)",
                        e.shown, lo, hi, n->get(), v, e.key));
      f.levels.push_back(v);
    }
    return f;
  }

  std::vector<double> read_levels(const toml::node& n, const FactorEntry& e,
                                  const ParameterInfo& info) const {
    const std::string key = e.shown + ".levels";
    const auto* a = n.as_array();
    if (a == nullptr)
      where_.fail(n.source(), fmt::format("{} must be a list of numbers, not {}", key, type_phrase(n)));
    if (a->size() < 2)
      where_.fail(n.source(),
                  fmt::format("{} has {} level(s); a factor needs at least 2 (a single value belongs in "
                              "[base.{}])",
                              key, a->size(), e.key.substr(0, e.key.find('.'))));
    std::vector<double> out;
    for (const auto& v : *a) {
      const double x = read_number(v, key, info, &n);
      if (std::find(out.begin(), out.end(), x) != out.end())
        where_.fail(located(v, n), fmt::format("{}: level {} appears twice", key, number_text(x)));
      out.push_back(x);
    }
    std::sort(out.begin(), out.end());
    return out;
  }

  // A number for `info`'s key: TOML integers only for integer keys, checked
  // against the declared range.
  double read_number(const toml::node& v, const std::string& key, const ParameterInfo& info,
                     const toml::node* parent = nullptr) const {
    const auto& where = parent ? located(v, *parent) : v.source();
    std::optional<double> x;
    if (info.kind == ParameterKind::integer) {
      if (const auto* i = v.as_integer())
        x = static_cast<double>(i->get());
      else
        where_.fail(where,
                    fmt::format("{}: {} must be an integer, as {} takes whole numbers{}", key, value_text(v),
                                info.key, v.is_floating_point() ? " (written without a decimal point)" : ""));
    } else {
      x = number_of(v);
      if (!x)
        where_.fail(where,
                    fmt::format("{}: {} must be a number, not {}", key, value_text(v), type_phrase(v)));
    }
    where_.checked(where, key, [&] { engine::check_in_range(info, *x); });
    return *x;
  }

  const Design& d_;
  const Locator& where_;
};

}  // namespace

std::vector<Factor> read_factors(const toml::node* factors, const Design& d, const Locator& where) {
  return FactorReader(d, where).read(factors);
}

}  // namespace triaxcal::study::detail
