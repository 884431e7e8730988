#pragma once
// Typed errors. The CLI turns each into one line on stderr and a non-zero
// exit status; nothing in the engine prints or exits on its own.
#include <stdexcept>
#include <string>

namespace triaxcal::engine {

// Bad input from a user: a file, key or value at fault. The message names it.
class InputError : public std::runtime_error {
 public:
  using std::runtime_error::runtime_error;
};

// A simulation that cannot go on (a particle escaped, a value became NaN).
// Studies record it as a failed run with this message.
class SimulationError : public std::runtime_error {
 public:
  using std::runtime_error::runtime_error;
};

}  // namespace triaxcal::engine
