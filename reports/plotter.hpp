#pragma once
// gnuplot figures for the reports (study, calibration and diagnosis): a
// data file and a script per figure, drawn to SVG and PNG, each written to
// a temporary name and renamed into place, so a figure is either whole or
// absent. Without gnuplot the figures are skipped with a note, never an error.
#include <filesystem>
#include <string>

namespace triaxcal::reports {

// A file-name-safe form of s (letters, digits and '-' kept, others '_').
std::string slug(const std::string& s);
// "50kPa" for 50.0.
std::string pressure_slug(double p);
// A gnuplot single-quoted string.
std::string gq(const std::string& s);
// A label for gnuplot's enhanced text: underscores shown as such.
std::string glabel(const std::string& s);
// A POSIX shell single-quoted word.
std::string shell_quote(const std::string& s);

struct Figure {
  std::string stem;     // figures/<stem>.svg|png
  std::string caption;
};

// The Markdown that shows a figure of figures/ with links to its PNG and script.
std::string md_figure(const Figure& f);

class Plotter {
 public:
  Plotter(std::filesystem::path dir, std::string gnuplot);
  [[nodiscard]] bool available() const { return available_; }
  // Writes <stem>.dat with `data` and <stem>.gp with `body` (where @DATA@
  // stands for the data file's path), runs gnuplot; true when both the SVG
  // and the PNG are valid, else false with the reason in `why`.
  bool draw(const std::string& stem, const std::string& data, const std::string& body, std::string& why);

 private:
  std::filesystem::path dir_;
  std::string gnuplot_;
  std::string png_terminal_;
  bool available_ = false;
};

}  // namespace triaxcal::reports
