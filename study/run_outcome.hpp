#pragma once
// A finished triaxial test as the results database stores it: the sampled
// curve (every column of the shear phase) and the scalar responses.
#include "engine/protocol/triaxial_test.hpp"
#include "results_db/results_db.hpp"

namespace triaxcal::study {

results_db::RunOutcome to_outcome(const engine::TriaxialResult& result);

// The standard columns of a stored curve back as a TestCurve (recording
// form), for responses, analyses and reports.
engine::TestCurve curve_from_stored(const results_db::CurveData& data, double confining_pressure_kPa,
                                    const std::string& measurement);

}  // namespace triaxcal::study
