#include "reports/csv.hpp"

#include <catch2/catch.hpp>
#include <string>

#include "reports/tables.hpp"

using namespace triaxcal;

TEST_CASE("csv_cell quotes exactly the cells RFC 4180 requires", "[report][csv]") {
  CHECK(reports::csv_cell("plain text 1.5e-3") == "plain text 1.5e-3");
  CHECK(reports::csv_cell("") == "");
  CHECK(reports::csv_cell("a,b") == "\"a,b\"");
  CHECK(reports::csv_cell("two\nlines") == "\"two\nlines\"");
  // A lone carriage return breaks a line for many readers: quoted too.
  CHECK(reports::csv_cell("carriage\rreturn") == "\"carriage\rreturn\"");
  CHECK(reports::csv_cell("crlf\r\n") == "\"crlf\r\n\"");
  // Quotes are doubled inside the quoted cell.
  CHECK(reports::csv_cell("say \"hi\"") == "\"say \"\"hi\"\"\"");
  CHECK(reports::csv_cell("\"") == "\"\"\"\"");
}

TEST_CASE("csv_row joins quoted cells with commas", "[report][csv]") {
  CHECK(reports::csv_row({}) == "");
  CHECK(reports::csv_row({"key", "error"}) == "key,error");
  CHECK(reports::csv_row({"k1", "a,b", "", "x\ry"}) == "k1,\"a,b\",,\"x\ry\"");
}

TEST_CASE("a report table's CSV quotes a carriage return in a cell", "[report][csv]") {
  reports::Table t;
  t.headers = {"factor", "note"};
  t.rows = {{"mu\r", "n/a"}};
  CHECK(reports::to_csv(t) == "factor,note\n\"mu\r\",\n");
}
