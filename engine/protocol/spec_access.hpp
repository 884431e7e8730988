#pragma once
// The bridge between parameter-table keys ("material.young_modulus_MPa", in
// the units of the key's name) and the fields of TriaxialSpec (SI units), so
// that the spec reader, the design expansion and the calibrator can set and
// read any parameter by its key. The mapping is one small table in
// spec_access.cpp (key -> member); the unit conversion follows from the
// unit the parameter table declares for the key.
#include <string>
#include <string_view>

#include "engine/params/parameter_table.hpp"
#include "engine/protocol/triaxial_spec.hpp"

namespace triaxcal::engine {

// Sets a numeric (real or integer) parameter from a value in the key's units
// (MPa, mm, kPa, ...), converted to SI. The value is checked against the
// declared range (integers must be whole numbers). Throws InputError for an
// undeclared key, a key that is not numeric, or a value out of range.
void set_parameter(TriaxialSpec& spec, std::string_view key, double value);

// A numeric parameter in the key's units. For a value stored by
// set_parameter(spec, key, v), get_parameter(spec, key) == v exactly (see
// si_to_key_units). Throws InputError for an undeclared or non-numeric key.
double get_parameter(const TriaxialSpec& spec, std::string_view key);

// Sets a choice parameter ("material.rolling_model" = "epsd2"). Throws
// InputError for an undeclared key, a key that is not a choice, or a value
// that is not one of the declared choices (the message lists them).
void set_choice(TriaxialSpec& spec, std::string_view key, std::string_view value);

// The current value of a choice parameter, spelled as in the table.
std::string get_choice(const TriaxialSpec& spec, std::string_view key);

// Unit conversion for a value given in `unit` (a unit string of the
// parameter table: "MPa", "kPa", "mm", "kg/m^3", ...). Throws
// std::logic_error for a unit the conversion does not know (a table entry
// with a new unit must be added to the conversion list).
double key_units_to_si(std::string_view unit, double value);

// The inverse of key_units_to_si. Among the doubles that key_units_to_si
// maps onto `si` it returns the one with the shortest decimal spelling, so
// that a value a user typed (0.35 mm) comes back as typed, not as
// 0.35000000000000003; the result is deterministic.
double si_to_key_units(std::string_view unit, double si);

}  // namespace triaxcal::engine
