#pragma once
// A progress line on stderr: redrawn in place on a terminal, or printed as
// plain lines at every tenth of the work when stderr is a file or a pipe.
#include <chrono>
#include <string>

namespace triaxcal::cli {

class ProgressLine {
 public:
  ProgressLine();
  // `fraction` of the current task in [0, 1]; `text` what to show after it.
  void update(const std::string& task, double fraction, const std::string& text);
  // Ends the line (on a terminal) so later output starts on a fresh line.
  void finish();

 private:
  bool tty_;
  std::string task_;
  int last_decile_ = -1;
  std::chrono::steady_clock::time_point last_draw_;
  bool drawn_ = false;
};

}  // namespace triaxcal::cli
