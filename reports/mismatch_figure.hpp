#pragma once
// Figures of the diagnosis (issue 7): the mismatch map as a heat map, and
// recorded and simulated curves overlaid, drawn with the reports' Plotter
// (gnuplot, SVG and PNG; nothing drawn and a reason given without it).
#include <optional>
#include <string>
#include <vector>

#include "engine/measure/test_curve.hpp"
#include "reports/plotter.hpp"
#include "study/diagnosis/mismatch_map.hpp"

namespace triaxcal::reports {

// The mismatch map as a heat map: one row per (confining pressure, curve),
// one column per strain range (small_strain ... critical_state). The colour
// is the cell's bias over its significance threshold (bias_ratio: blue where
// the model is below the recording, red above, saturating at +-2), the
// number in a cell is that ratio, and a significant cell (|bias| or rmse
// beyond the threshold: a cell can be significant with |ratio| < 1, for
// instance where the curves cross inside it) is marked with a star and a
// heavy border; ranges left out of the map are blank.
// nullopt with `why` when the map is empty or gnuplot fails.
std::optional<Figure> draw_mismatch_figure(Plotter& plotter, const study::diagnosis::MismatchMap& map,
                                           const std::string& stem, std::string& why);

// One curve of an overlay, e.g. "recorded", "before", "after".
struct LabelledCurve {
  std::string label;
  engine::TestCurve curve;
};

// The curves of one confining pressure.
struct OverlayTest {
  double confining_pressure_kPa = 0.0;
  std::vector<LabelledCurve> curves;
};

// Recorded and simulated curves overlaid against eps_a (%), one colour per
// confining pressure, one line style per label (a label named "recorded"
// is drawn as points): two figures, <stem>_q (q/sigma3) and <stem>_eps_v
// (eps_v, contraction positive). The Plotter replays the last plot for its
// PNG, which a gnuplot multiplot does not survive, hence two figures rather
// than two panels. Returns the figures drawn (empty, with `why`, when none
// could be).
std::vector<Figure> draw_overlay_figure(Plotter& plotter, const std::vector<OverlayTest>& tests,
                                        const std::string& stem, std::string& why);

}  // namespace triaxcal::reports
