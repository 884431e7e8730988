#pragma once
// The digest behind run and packing keys (study/design.hpp: run_key,
// packing_key), exposed so a test can check it against known vectors.
#include <string>
#include <string_view>

namespace triaxcal::study {

// SHA-1 of `bytes`, as 40 lowercase hex digits (FIPS 180-4).
std::string sha1_hex(std::string_view bytes);

}  // namespace triaxcal::study
