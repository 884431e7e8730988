#pragma once
// Exit statuses of the command line, and the exception a verb throws to end
// with one of them (main.cpp catches it and prints its one-line message).
#include <stdexcept>
#include <string>

namespace triaxcal::cli {

inline constexpr int kExitInputError = 2;    // bad file, key or value
inline constexpr int kExitRunFailed = 3;     // a simulation could not finish
// After SIGINT or SIGTERM: 128 + the signal (cli/interrupt.hpp).

class ExitWith : public std::runtime_error {
 public:
  ExitWith(int code, const std::string& message) : std::runtime_error(message), code_(code) {}
  [[nodiscard]] int code() const { return code_; }

 private:
  int code_;
};

}  // namespace triaxcal::cli
