#include "engine/protocol/triaxial_spec.hpp"

#include "engine/params/parameter_table.hpp"
#include "engine/protocol/spec_access.hpp"

namespace triaxcal::engine {

TriaxialSpec TriaxialSpec::from_table_defaults() {
  // Through the key map (spec_access.cpp), the one place a key meets its
  // member and its unit conversion: a new table key needs no line here.
  TriaxialSpec s;
  for (const auto& p : parameter_table()) {
    if (p.kind == ParameterKind::choice)
      set_choice(s, p.key, p.default_choice());
    else if (p.numeric())
      set_parameter(s, p.key, p.default_value);
  }
  return s;
}

}  // namespace triaxcal::engine
