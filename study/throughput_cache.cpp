#include "study/throughput_cache.hpp"

#include <algorithm>
#include <cstdlib>
#include <cstring>
#include <elf.h>
#include <fmt/core.h>
#include <fstream>
#include <link.h>
#include <nlohmann/json.hpp>
#include <sstream>
#include <unistd.h>

#include "engine/version.hpp"
#include "results_db/results_db.hpp"
#include "study/throughput_probe.hpp"

namespace triaxcal::study {
namespace {

namespace fs = std::filesystem;
using nlohmann::json;

constexpr std::size_t kMaxEntries = 8;

// The GNU build-id note of the main executable (the first object
// dl_iterate_phdr reports), as hex; empty when it has none.
int find_build_id(dl_phdr_info* info, std::size_t, void* out) {
  auto& hex = *static_cast<std::string*>(out);
  for (int i = 0; i < info->dlpi_phnum; ++i) {
    const auto& ph = info->dlpi_phdr[i];
    if (ph.p_type != PT_NOTE) continue;
    const auto* p = reinterpret_cast<const unsigned char*>(info->dlpi_addr + ph.p_vaddr);
    const auto* end = p + ph.p_memsz;
    while (p + sizeof(ElfW(Nhdr)) <= end) {
      ElfW(Nhdr) note;
      std::memcpy(&note, p, sizeof note);
      const auto* name = p + sizeof note;
      const auto* desc = name + ((note.n_namesz + 3u) & ~3u);
      if (note.n_type == NT_GNU_BUILD_ID && note.n_namesz == 4 && std::memcmp(name, "GNU", 4) == 0 &&
          desc + note.n_descsz <= end) {
        for (std::size_t k = 0; k < note.n_descsz; ++k) hex += fmt::format("{:02x}", desc[k]);
        return 1;
      }
      p = desc + ((note.n_descsz + 3u) & ~3u);
    }
  }
  return 1;  // only the main executable: stop after the first object
}

std::string executable_identity() {
  std::string hex;
  dl_iterate_phdr(&find_build_id, &hex);
  if (!hex.empty()) return hex;
  std::error_code ec;
  const fs::path exe = fs::read_symlink("/proc/self/exe", ec);
  if (ec) return "unknown";
  const auto size = fs::file_size(exe, ec);
  const auto time = fs::last_write_time(exe, ec);
  return fmt::format("size {} mtime {}", size, time.time_since_epoch().count());
}

json to_json(const CachedThroughput& e) {
  return {{"build", e.build},
          {"host", e.host},
          {"measured_at", e.measured_at},
          {"particle_steps_per_s",
           {{"growth", e.figures.growth},
            {"dense", e.figures.dense},
            {"growth_rolling", e.figures.growth_rolling},
            {"dense_rolling", e.figures.dense_rolling}}}};
}

std::optional<CachedThroughput> from_json(const json& j) {
  CachedThroughput e;
  e.build = j.at("build").get<std::string>();
  e.host = j.at("host").get<std::string>();
  e.measured_at = j.at("measured_at").get<std::string>();
  const auto& f = j.at("particle_steps_per_s");
  e.figures = {f.at("growth").get<double>(), f.at("dense").get<double>(), f.at("growth_rolling").get<double>(),
               f.at("dense_rolling").get<double>()};
  for (double v : {e.figures.growth, e.figures.dense, e.figures.growth_rolling, e.figures.dense_rolling})
    if (!(v > 0.0)) return std::nullopt;
  return e;
}

std::vector<CachedThroughput> read_entries(const fs::path& file) {
  std::vector<CachedThroughput> out;
  std::ifstream in(file);
  if (!in) return out;
  try {
    const json j = json::parse(in);
    for (const auto& item : j.at("entries"))
      if (auto e = from_json(item)) out.push_back(std::move(*e));
  } catch (const std::exception&) {
    out.clear();  // a damaged cache is an empty one
  }
  return out;
}

}  // namespace

std::string engine_build_key() {
  return fmt::format("engine {}, build {}", engine::kEngineVersion, executable_identity());
}

std::string this_host() {
  char buf[256] = {};
  if (gethostname(buf, sizeof buf - 1) != 0) return "unknown";
  return buf;
}

fs::path default_throughput_cache_file() {
  const char* xdg = std::getenv("XDG_CACHE_HOME");
  const char* home = std::getenv("HOME");
  fs::path dir = xdg && *xdg ? fs::path(xdg) : home && *home ? fs::path(home) / ".cache" : fs::temp_directory_path();
  return dir / "triaxcal" / "engine_throughput.json";
}

std::optional<CachedThroughput> read_cached_throughput(const fs::path& file, const std::string& build,
                                                       const std::string& host) {
  for (auto& e : read_entries(file))
    if (e.build == build && e.host == host) return e;
  return std::nullopt;
}

void store_cached_throughput(const fs::path& file, const CachedThroughput& entry) {
  std::vector<CachedThroughput> entries = read_entries(file);
  std::erase_if(entries, [&](const CachedThroughput& e) { return e.build == entry.build && e.host == entry.host; });
  entries.insert(entries.begin(), entry);  // most recent first
  if (entries.size() > kMaxEntries) entries.resize(kMaxEntries);
  json j;
  j["entries"] = json::array();
  for (const auto& e : entries) j["entries"].push_back(to_json(e));
  fs::create_directories(file.parent_path());
  // Another process may write at the same time: each writes its own
  // temporary file, and the last rename wins whole.
  const fs::path tmp = file.string() + fmt::format(".{}.tmp", getpid());
  {
    std::ofstream out(tmp);
    out << j.dump(2) << '\n';
    if (!out) throw std::runtime_error("cannot write " + tmp.string());
  }
  fs::rename(tmp, file);
}

ThroughputSource throughput_for_this_build(const fs::path& file, bool remeasure, const std::function<bool()>& cancelled) {
  ThroughputSource s;
  s.file = file;
  const std::string build = engine_build_key();
  const std::string host = this_host();
  if (!remeasure)
    if (auto cached = read_cached_throughput(file, build, host)) {
      s.throughput = std::move(*cached);
      return s;
    }
  s.throughput = {measure_engine_throughput(cancelled), build, host, results_db::utc_now()};
  s.measured_now = true;
  try {
    store_cached_throughput(file, s.throughput);
  } catch (const std::exception& e) {
    // A cache that cannot be written costs a measurement next time, not the plan.
    s.note = fmt::format("not cached ({})", e.what());
  }
  return s;
}

}  // namespace triaxcal::study
