// Run and packing keys (study/design.hpp). A key is a hash of the canonical
// text of the inputs, so it is the same on every machine and for every
// thread count, and changes with anything that can change the result.
// SHA-1 is used as a content address, not for security: collisions between
// honest inputs are not a concern at study sizes.
#include "study/run_key.hpp"

#include <type_traits>

#include <fmt/core.h>
#include <boost/uuid/detail/sha1.hpp>

#include "engine/params/parameter_table.hpp"
#include "engine/protocol/spec_access.hpp"
#include "engine/version.hpp"
#include "study/design.hpp"
#include "study/spec_file.hpp"

namespace triaxcal::study {
namespace {

// The inputs the prepared (grown) specimen does not depend on. Preparation
// (engine/protocol/triaxial_test.cpp) generates the specimen and grows it
// in the cell at specimen.preparation_friction; the particle sliding
// friction, the whole [test] section (confining pressure, strain rate,
// final strain, measurement, middle layers, their span), run.local_damping
// (shear only: preparation uses run.preparation_damping), run.output_rows
// and run.threads act only later. Everything else stays in the key, even
// inputs growth may not read (servo settings, consolidation tolerance): a
// key that says too much costs a cache miss, one that says too little
// gives a wrong packing.
bool packing_ignores(std::string_view key) {
  return key == "material.sliding_friction" || key.starts_with("test.") || key == "run.local_damping" ||
         key == "run.output_rows" || key == "run.threads";
}

std::string keyed_text(std::string_view prefix, const engine::TriaxialSpec& spec) {
  return std::string(prefix) + canonical_spec_text(spec) + "\nengine_version = " + engine::kEngineVersion +
         "\n";
}

}  // namespace

std::string sha1_hex(std::string_view bytes) {
  boost::uuids::detail::sha1 h;
  h.process_bytes(bytes.data(), bytes.size());
  boost::uuids::detail::sha1::digest_type digest;
  h.get_digest(digest);
  // Boost before 1.86 gives five 32-bit words, later versions 20 bytes.
  using Element = std::remove_all_extents_t<decltype(digest)>;
  std::string out;
  for (const auto word : digest) {
    if constexpr (sizeof(Element) == 1)
      out += fmt::format("{:02x}", static_cast<unsigned>(word));
    else
      out += fmt::format("{:08x}", static_cast<std::uint32_t>(word));
  }
  return out;
}

std::string run_key(const engine::TriaxialSpec& spec) {
  engine::TriaxialSpec s = spec;
  s.threads = 1;  // results are identical for any thread count
  return sha1_hex(keyed_text("", s));
}

std::string packing_key(const engine::TriaxialSpec& spec) {
  engine::TriaxialSpec s = spec;
  for (const auto& p : engine::parameter_table()) {
    if (!packing_ignores(p.key)) continue;
    if (p.kind == engine::ParameterKind::choice)
      engine::set_choice(s, p.key, p.default_choice());
    else if (p.numeric())
      engine::set_parameter(s, p.key, p.default_value);
  }
  return sha1_hex(keyed_text("# packing\n", s));
}

}  // namespace triaxcal::study
