#pragma once
// Recordings: one drained triaxial test per CSV file, in the format of
// docs/design.md section 6. Laboratory data is read with read_recording; a
// simulation writes its curve with write_recording, so both meet as a
// TestCurve and go through the same compute_responses.
//
//   # recording: drained triaxial compression
//   # confining_pressure_kPa: 150        (required)
//   # measurement: global                (or middle_layers; default global)
//   axial_strain,deviator_stress_kPa,volumetric_strain[,radial_strain][,...]
//   0.0000,0.0,0.00000
//
// Sign convention: compression and contraction positive; strains are
// fractions; stresses in kPa.
#include <map>
#include <string>
#include <vector>

#include "engine/measure/test_curve.hpp"

namespace triaxcal::engine {

// A column the format does not define (time, mean stress, a lab's own
// notes): kept as the text of its cells so that reading and writing a file
// loses nothing, and ignored by the responses.
struct ExtraColumn {
  std::string name;
  std::vector<std::string> cells;  // one per row, trimmed; may be empty text
};

struct Recording {
  // Every `# key: value` header line except confining_pressure_kPa and
  // measurement, which live in `curve` (one copy of each value). Unknown
  // keys are kept so that a file survives a read/write round trip.
  std::map<std::string, std::string> header;
  TestCurve curve;
  std::vector<ExtraColumn> extra_columns;  // in file order, after the defined ones
};

// Reads a recording. Throws InputError "path:line: reason" for a file that
// cannot be opened, is empty, lacks a required column or the
// confining_pressure_kPa header, has a cell that is not a number, a row
// with the wrong number of cells, a duplicate key or column, or an unknown
// measurement. An empty radial_strain cell reads as NaN (not measured).
Recording read_recording(const std::string& path);

// The same, from text already in memory; `source` names it in errors.
Recording parse_recording(const std::string& text, const std::string& source);

// Writes a recording atomically (a temporary file in the same folder, then
// a rename), so a reader never sees half a file and an old file survives a
// failed write. Numbers are written in the shortest form that reads back
// to the same double. Throws InputError naming the path for inconsistent
// input (column lengths, a non-finite required value, a newline in a header
// value) or a failed write.
void write_recording(const std::string& path, const Recording& recording);

// Appends a numeric extra column (shortest round-trip text; NaN as an
// empty cell). Its length must equal the curve's at write time.
void add_column(Recording& recording, std::string name, const std::vector<double>& values);

}  // namespace triaxcal::engine
