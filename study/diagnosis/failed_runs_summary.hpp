#pragma once
// What a candidate's re-calibration lost to failed runs, said in its
// evidence: a search whose points near the answer failed (a box with rough
// platens that never held sigma3, engine 0.2.2) stops there, and without
// the count it reads as one that found no better fit.
#include <string>

#include "study/calibration/calibration.hpp"

namespace triaxcal::study::diagnosis {

// "" when no run failed; else "N of its runs failed, at P of its Q points
// (most often: REASON)", REASON the commonest error up to its first ';'.
std::string failed_runs_summary(const calibration::CalibrationResult& result);

}  // namespace triaxcal::study::diagnosis
