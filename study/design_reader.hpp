#pragma once
#include "study/toml_messages.hpp"
// Internal to the design reader: what design_file.cpp ([study], [base],
// the whole file) and design_factors.cpp ([factors]) share. Not part of
// the study API; include study/design.hpp instead.
#include <limits>
#include <optional>
#include <string>
#include <string_view>
#include <vector>

#include <fmt/core.h>
#include <toml++/toml.h>

#include "engine/core/errors.hpp"
#include "study/design.hpp"

namespace triaxcal::study::detail {

// The keys the [study] lists set, which neither a factor nor the base spec
// may set.
inline constexpr std::string_view kPressureKey = "test.confining_pressure_kPa";
inline constexpr std::string_view kSeedKey = "run.seed";


// An array element's region, or the array's when toml++ kept none.
inline const toml::source_region& located(const toml::node& element, const toml::node& array) {
  return element.source().begin.line != 0 ? element.source() : array.source();
}

// Messages "SOURCE:LINE: text" for one design file.
class Locator {
 public:
  explicit Locator(std::string source) : source_(std::move(source)) {}

  [[nodiscard]] std::string at(const toml::source_region& r) const {
    return r.begin.line != 0 ? fmt::format("{}:{}", source_, r.begin.line) : source_;
  }

  [[noreturn]] void fail(const toml::source_region& r, const std::string& message) const {
    throw engine::InputError(at(r) + ": " + message);
  }

  // Runs a check from the engine, whose messages start with the table key,
  // and puts the location and the design key in front of them.
  template <typename Check>
  void checked(const toml::source_region& r, const std::string& key, Check check) const {
    try {
      check();
    } catch (const engine::InputError& e) {
      fail(r, key + ": " + e.what());
    }
  }

  [[nodiscard]] const std::string& source() const { return source_; }

 private:
  std::string source_;
};

// Reads the [factors] table (nullptr: absent) of a design whose [study]
// and base spec are already in `d`; returns the factors in file order.
std::vector<Factor> read_factors(const toml::node* factors, const Design& d, const Locator& where);

}  // namespace triaxcal::study::detail
