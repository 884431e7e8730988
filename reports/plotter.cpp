#include "reports/plotter.hpp"

#include <cstdlib>
#include <fmt/core.h>
#include <fstream>
#include <sstream>
#include <unistd.h>

#include "reports/report.hpp"

namespace triaxcal::reports {
namespace fs = std::filesystem;
namespace {

bool starts_with_bytes(const fs::path& p, const std::string& prefix) {
  std::ifstream in(p, std::ios::binary);
  std::string head(prefix.size(), '\0');
  in.read(head.data(), static_cast<std::streamsize>(head.size()));
  return in.gcount() == static_cast<std::streamsize>(prefix.size()) && head == prefix;
}

bool valid_svg(const fs::path& p) { return starts_with_bytes(p, "<?xml") || starts_with_bytes(p, "<svg"); }
bool valid_png(const fs::path& p) { return starts_with_bytes(p, std::string("\x89PNG\r\n\x1a\n", 8)); }

}  // namespace

std::string slug(const std::string& s) {
  std::string out;
  for (const char c : s) out += (std::isalnum(static_cast<unsigned char>(c)) || c == '-') ? c : '_';
  return out;
}

std::string pressure_slug(double p) { return slug(fmt::format("{:g}kPa", p)); }

// A gnuplot single-quoted string.
std::string gq(const std::string& s) {
  std::string out = "'";
  for (const char c : s) out += c == '\'' ? std::string("''") : std::string(1, c);
  return out + "'";
}

// A label for gnuplot's enhanced text: underscores shown as such.
std::string glabel(const std::string& s) {
  std::string out;
  for (const char c : s) {
    if (c == '_' || c == '^' || c == '{' || c == '}' || c == '@') out += '\\';
    out += c;
  }
  return gq(out);
}

std::string shell_quote(const std::string& s) {
  std::string out = "'";
  for (const char c : s) out += c == '\'' ? std::string("'\\''") : std::string(1, c);
  return out + "'";
}

std::string md_figure(const Figure& f) {
  return fmt::format("![{0}](figures/{1}.svg)\n\n*{0}* ([PNG](figures/{1}.png), [gnuplot script](figures/{1}.gp))\n\n",
                     f.caption, f.stem);
}

Plotter::Plotter(fs::path dir, std::string gnuplot) : dir_(std::move(dir)), gnuplot_(std::move(gnuplot)) {
  fs::create_directories(dir_);
  const std::string probe = shell_quote(gnuplot_) + " -e \"set terminal pngcairo\" >/dev/null 2>&1";
  available_ = std::system((shell_quote(gnuplot_) + " --version >/dev/null 2>&1").c_str()) == 0;
  png_terminal_ = std::system(probe.c_str()) == 0 ? "pngcairo size 800,600" : "png size 800,600";
}

bool Plotter::draw(const std::string& stem, const std::string& data, const std::string& body, std::string& why) {
  if (!available_) {
    why = "gnuplot not found (" + gnuplot_ + ")";
    return false;
  }
  const fs::path dat = dir_ / (stem + ".dat"), gp = dir_ / (stem + ".gp");
  const fs::path svg = dir_ / (stem + ".svg"), png = dir_ / (stem + ".png");
  const std::string tag = ".tmp-" + std::to_string(getpid());
  const fs::path svg_tmp = svg.string() + tag, png_tmp = png.string() + tag;
  write_file_atomic(dat.string(), data);
  std::string b = body;
  for (std::size_t at; (at = b.find("@DATA@")) != std::string::npos;) b.replace(at, 6, gq(dat.string()));
  const std::string script = "# regenerate with: gnuplot " + gp.filename().string() +
                             " (writes " + svg.filename().string() + " and " + png.filename().string() + ")\n" +
                             "set terminal svg size 640,480 enhanced font 'Sans,11' background '#ffffff'\n" +
                             "set output " + gq(svg_tmp.string()) + "\n" + b +
                             "set terminal " + png_terminal_ + " enhanced font 'Sans,10'\n" +
                             "set output " + gq(png_tmp.string()) + "\nreplot\nunset output\n";
  write_file_atomic(gp.string(), script);
  const fs::path log = dir_ / (stem + ".log");
  const int rc = std::system((shell_quote(gnuplot_) + " " + shell_quote(gp.string()) + " >" + shell_quote(log.string()) +
                              " 2>&1")
                                 .c_str());
  std::error_code ec;
  if (rc != 0 || !fs::exists(svg_tmp) || !fs::exists(png_tmp) || !valid_svg(svg_tmp) || !valid_png(png_tmp)) {
    std::ifstream in(log);
    std::stringstream ss;
    ss << in.rdbuf();
    why = fmt::format("gnuplot failed (exit {}): {}", rc, ss.str().substr(0, 300));
    fs::remove(svg_tmp, ec);
    fs::remove(png_tmp, ec);
    return false;
  }
  fs::rename(svg_tmp, svg);
  fs::rename(png_tmp, png);
  fs::remove(log, ec);
  return true;
}

}  // namespace triaxcal::reports
