#pragma once
// The measured engine throughput (study/throughput_probe.hpp), kept per
// build and machine in a small JSON file under the user's cache folder, so
// that a plan measures it once per build rather than reading it off
// whatever runs a database happens to hold. An entry is keyed by the
// engine version, the executable's build id and the host name; a new build
// or another machine measures again.
#include <filesystem>
#include <functional>
#include <optional>
#include <string>

#include "study/cost_model.hpp"

namespace triaxcal::study {

struct CachedThroughput {
  EngineThroughput figures;
  std::string build;        // engine_build_key()
  std::string host;
  std::string measured_at;  // UTC, ISO 8601
};

// "engine <version>, build <GNU build id of the running executable>"; without
// a build-id note, the executable's size and modification time stand in.
std::string engine_build_key();

// $XDG_CACHE_HOME/triaxcal/engine_throughput.json, else
// $HOME/.cache/triaxcal/engine_throughput.json, else the same name in the
// system's temporary folder.
std::filesystem::path default_throughput_cache_file();

// The entry of `build` on `host`, when the file has one. A missing,
// unreadable or malformed file is an empty cache (it is measured again).
std::optional<CachedThroughput> read_cached_throughput(const std::filesystem::path& file, const std::string& build,
                                                       const std::string& host);

// Adds or replaces the entry of its build and host, keeping the most recent
// entries of other builds (up to 8 in all); the file is replaced atomically.
void store_cached_throughput(const std::filesystem::path& file, const CachedThroughput& entry);

// The figures of this build on this host: the cached entry, or (when there
// is none or `remeasure`) a new measurement, stored in the file.
struct ThroughputSource {
  CachedThroughput throughput;
  bool measured_now = false;
  std::filesystem::path file;
  std::string note;  // why a new measurement could not be cached ("" when it was)
};
ThroughputSource throughput_for_this_build(const std::filesystem::path& file, bool remeasure,
                                           const std::function<bool()>& cancelled = {});

// This machine's host name ("unknown" when it cannot be read).
std::string this_host();

}  // namespace triaxcal::study
