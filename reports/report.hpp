#pragma once
// `triaxcal report` (issue 5): a study's report regenerated from the
// database alone, in a folder:
//   index.md            the design, run counts and failures, the sensitivity,
//                       coupled-effects, surface-quality and Sobol tables, the figures
//   tables/*.csv, *.tex the same tables as CSV and LaTeX (booktabs)
//   figures/*.svg, *.png (gnuplot) stress-strain and volumetric curves of each
//                       factor's levels, a tornado chart per response (oat),
//                       the graphic method's interaction plots (pairwise /
//                       factorial grids), contour plots of the fitted surface
//                       for the coupled pairs
//   figures/*.gp, *.dat the gnuplot scripts and data behind each figure
// A calibrate or diagnose study with a stored calibration gets its
// calibration section too (reports/calibration_report.hpp).
// Files are written to a temporary name and renamed into place.
#include <string>
#include <vector>

#include "results_db/results_db.hpp"
#include "study/analyze.hpp"

namespace triaxcal::reports {

struct ReportOptions {
  std::string gnuplot = "gnuplot";  // the program (searched in PATH)
  bool figures = true;
};

struct ReportResult {
  std::string index_path;
  std::vector<std::string> figures;  // relative to the folder, each .svg and .png
  std::vector<std::string> tables;   // relative to the folder
  std::vector<std::string> notes;    // figures that could not be drawn, and why
};

ReportResult write_report(const results_db::ResultsDb& db, const std::string& study, const std::string& out_dir,
                          const ReportOptions& options = {});

// The same from an analysis already computed (the database still gives the curves).
ReportResult write_report(const results_db::ResultsDb& db, const study::StudyAnalysis& analysis,
                          const std::string& out_dir, const ReportOptions& options = {});

// Writes `text` to path.tmp-PID and renames it onto path.
void write_file_atomic(const std::string& path, const std::string& text);

}  // namespace triaxcal::reports
