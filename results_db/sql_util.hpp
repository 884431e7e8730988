#pragma once
// Small helpers shared by the files of results_db/. Internal.
#include <SQLiteCpp/Column.h>
#include <SQLiteCpp/Statement.h>
#include <cmath>
#include <cstdint>
#include <limits>
#include <string>

namespace triaxcal::results_db::detail {

// SQL has no NaN: a NaN is bound as NULL and a NULL reads back as NaN.
inline void bind_real(SQLite::Statement& st, int index, double v) {
  if (std::isnan(v)) {
    st.bind(index);
  } else {
    st.bind(index, v);
  }
}

inline double real_or_nan(const SQLite::Column& c) {
  return c.isNull() ? std::numeric_limits<double>::quiet_NaN() : c.getDouble();
}

inline double real_or_zero(const SQLite::Column& c) { return c.isNull() ? 0.0 : c.getDouble(); }

inline std::string text_or_empty(const SQLite::Column& c) { return c.isNull() ? std::string() : c.getString(); }

// A uint64 seed lives in SQLite's int64 as the same bit pattern.
inline std::int64_t seed_to_sql(std::uint64_t seed) { return static_cast<std::int64_t>(seed); }
inline std::uint64_t seed_from_sql(std::int64_t v) { return static_cast<std::uint64_t>(v); }

}  // namespace triaxcal::results_db::detail
