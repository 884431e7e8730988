#pragma once
// File helpers the tests share.
#include <filesystem>
#include <fstream>
#include <sstream>
#include <string>

namespace triaxcal::test_support {

inline std::string read_all(const std::filesystem::path& p) {
  std::ifstream in(p, std::ios::binary);
  std::stringstream ss;
  ss << in.rdbuf();
  return ss.str();
}

inline bool starts_with(const std::string& s, const std::string& prefix) {
  return s.compare(0, prefix.size(), prefix) == 0;
}

}  // namespace triaxcal::test_support
