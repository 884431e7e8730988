#include "study/diagnosis/failed_runs_summary.hpp"

#include <fmt/core.h>
#include <map>

namespace triaxcal::study::diagnosis {
namespace {

// An error's first clause: the reason without the detail (the window's
// stresses, the frictions tried), so that one cause counts once.
std::string first_clause(const std::string& error) {
  constexpr std::size_t kMaxReason = 160;
  std::string s = error.substr(0, error.find(';'));
  if (s.size() > kMaxReason) s = s.substr(0, kMaxReason) + "...";
  return s.empty() ? "no reason stored" : s;
}

}  // namespace

std::string failed_runs_summary(const calibration::CalibrationResult& result) {
  int failed = 0, points_hit = 0;
  std::map<std::string, int> reasons;
  for (const auto& e : result.history) {
    bool hit = false;
    for (const auto& run : e.runs)
      if (!run.ok) {
        ++failed;
        hit = true;
        ++reasons[first_clause(run.error)];
      }
    points_hit += hit ? 1 : 0;
  }
  if (failed == 0) return "";
  auto commonest = reasons.begin();
  for (auto it = reasons.begin(); it != reasons.end(); ++it)
    if (it->second > commonest->second) commonest = it;
  return fmt::format("{} of its runs failed, at {} of its {} points (most often: {})", failed, points_hit,
                     result.history.size(), commonest->first);
}

}  // namespace triaxcal::study::diagnosis
