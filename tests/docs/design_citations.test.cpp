// The repository explains itself: every citation of the design document
// ("<the document> section N", "sections N and M", "sections N, M and K",
// "section N, step S", "section 10, item K") names a heading `## N. Title`
// of docs/design.md, and a numbered step or item of that section where one
// is cited; no file cites the design brief or style notes that used to live
// outside the repository. The tree is walked with std::filesystem, not git,
// because the suite also runs in a `git archive` copy that has no .git.
//
// A citation may wrap onto the next comment line ("... (the document\n//
// section 3)"), so each file is read with its lines joined and their leading
// comment markers dropped. The document's name is spelt in pieces below so
// that this file is neither a citation nor a mention of the retired names.
#include <algorithm>
#include <catch2/catch.hpp>
#include <cstddef>
#include <filesystem>
#include <fstream>
#include <map>
#include <regex>
#include <set>
#include <sstream>
#include <string>
#include <vector>

namespace fs = std::filesystem;

namespace {

const std::string kDocument = std::string("docs/") + "design.md";
const std::vector<std::string> kRetiredNames = {std::string("DESIGN") + ".md", std::string("STYLE") + ".md"};

// One cited place: a section, and a step or item of it when `entry` > 0.
struct Reference {
  int section = 0;
  int entry = 0;
  std::string entry_kind;  // "step" or "item" (empty: the whole section)
  std::size_t line = 0;    // 1-based, in the citing file
};

// What docs/design.md holds: its `## N. Title` sections and, per section,
// the numbers of its top-level numbered list entries ("1. ...", outside
// fenced code), which are the steps and items citations name.
struct Outline {
  std::set<int> sections;
  std::map<int, std::set<int>> entries;
};

Outline outline_of(const std::string& text) {
  static const std::regex heading(R"(^## (\d+)\. \S.*)");
  static const std::regex other_heading(R"(^##? .*)");
  static const std::regex entry(R"(^(\d+)\. \S.*)");
  Outline out;
  std::istringstream in(text);
  std::string line;
  int current = -1;
  bool fenced = false;
  while (std::getline(in, line)) {
    if (!line.empty() && line.back() == '\r') line.pop_back();
    if (line.rfind("```", 0) == 0) {
      fenced = !fenced;
      continue;
    }
    if (fenced) continue;
    std::smatch m;
    if (std::regex_match(line, m, heading)) {
      current = std::stoi(m[1].str());
      out.sections.insert(current);
    } else if (std::regex_match(line, other_heading)) {
      current = -1;
    } else if (current >= 0 && std::regex_match(line, m, entry)) {
      out.entries[current].insert(std::stoi(m[1].str()));
    }
  }
  return out;
}

// The text with every line's leading blanks and comment markers (//, #, *,
// --, ;) dropped and the lines joined by one space; `line_starts` gets the
// offset of each original line in the result.
std::string joined_without_comment_markers(const std::string& text, std::vector<std::size_t>& line_starts) {
  std::string out;
  std::istringstream in(text);
  std::string line;
  while (std::getline(in, line)) {
    std::size_t k = 0;
    while (k < line.size()) {
      const char c = line[k];
      if (c == ' ' || c == '\t' || c == '\r' || c == '/' || c == '#' || c == '*' || c == ';' ||
          (c == '-' && k + 1 < line.size() && line[k + 1] == '-'))
        ++k;
      else
        break;
    }
    line_starts.push_back(out.size());
    out.append(line, k, std::string::npos);
    if (!out.empty() && out.back() == '\r') out.pop_back();
    out += ' ';
  }
  return out;
}

// Every section (and step or item) a text cites.
std::vector<Reference> citations_in(const std::string& text) {
  // After the document's name: "section(s)", then a list of numbers joined
  // by ",", "and" or ", and", each number optionally followed by
  // ", step S" or ", item K".
  static const std::regex list(
      R"(^(?:'s)?\s+\(?\s*sections?\s+(\d+(?:\s*,\s*(?:step|item)\s+\d+)?(?:(?:\s*,\s*and\s+|\s*,\s*|\s+and\s+)\d+(?:\s*,\s*(?:step|item)\s+\d+)?)*))");
  static const std::regex one(R"((\d+)(?:\s*,\s*(step|item)\s+(\d+))?)");
  std::vector<std::size_t> line_starts;
  const std::string joined = joined_without_comment_markers(text, line_starts);
  std::vector<Reference> refs;
  for (std::size_t at = joined.find(kDocument); at != std::string::npos; at = joined.find(kDocument, at + 1)) {
    const std::size_t after = at + kDocument.size();
    // Bounded, so the regex never runs over a whole file.
    const std::string tail = joined.substr(after, 200);
    std::smatch m;
    if (!std::regex_search(tail, m, list, std::regex_constants::match_continuous)) continue;
    const std::size_t line =
        static_cast<std::size_t>(std::upper_bound(line_starts.begin(), line_starts.end(), at) - line_starts.begin());
    const std::string numbers = m[1].str();
    for (auto it = std::sregex_iterator(numbers.begin(), numbers.end(), one); it != std::sregex_iterator(); ++it) {
      Reference r;
      r.section = std::stoi((*it)[1].str());
      if ((*it)[2].matched) {
        r.entry_kind = (*it)[2].str();
        r.entry = std::stoi((*it)[3].str());
      }
      r.line = line;
      refs.push_back(r);
    }
  }
  return refs;
}

// Why a reference does not resolve in the outline; empty when it does.
std::string unresolved(const Reference& r, const Outline& o) {
  if (!o.sections.count(r.section))
    return "section " + std::to_string(r.section) + ": docs/design.md has no heading \"## " +
           std::to_string(r.section) + ". ...\"";
  if (r.entry > 0) {
    const auto it = o.entries.find(r.section);
    if (it == o.entries.end() || !it->second.count(r.entry))
      return "section " + std::to_string(r.section) + ", " + r.entry_kind + " " + std::to_string(r.entry) +
             ": that section has no numbered entry " + std::to_string(r.entry) + ".";
  }
  return {};
}

std::string read_text(const fs::path& p) {
  std::ifstream in(p, std::ios::binary);
  std::ostringstream s;
  s << in.rdbuf();
  return s.str();
}

// Folders that are not the project's sources: build trees, outputs, VCS
// and tool folders, the peer benchmark's scratch space.
bool skipped_folder(const fs::path& relative) {
  const std::string name = relative.filename().string();
  const bool top = relative.has_parent_path() == false;
  if (top && (name.rfind("build", 0) == 0 || name == "out")) return true;
  if (!name.empty() && name[0] == '.' && name != ".ci") return true;  // .git, editor and tool caches
  return relative.generic_string() == "bench/peers/work";
}

// Data and binary files: databases, tables, packings, images, figures.
bool skipped_file(const fs::path& p) {
  static const std::set<std::string> kDataExtensions = {
      ".db", ".db-wal", ".db-shm", ".sqlite", ".csv", ".dat", ".png", ".svg", ".jpg", ".jpeg", ".gif",
      ".pdf", ".vtk", ".vtu", ".xlsx", ".gz", ".zip", ".tar", ".bin", ".o", ".a", ".so"};
  const std::string ext = p.extension().string();
  if (kDataExtensions.count(ext)) return true;
  if (ext == ".txt" && p.filename() != "CMakeLists.txt") return true;  // packings, probe outputs
  return false;
}

struct SourceFile {
  std::string path;  // relative to the source root
  std::string text;
};

std::vector<SourceFile> source_files(const fs::path& root) {
  std::vector<SourceFile> files;
  std::error_code ec;
  fs::recursive_directory_iterator it(root, fs::directory_options::skip_permission_denied, ec);
  for (; !ec && it != fs::recursive_directory_iterator(); it.increment(ec)) {
    const fs::path relative = fs::relative(it->path(), root);
    if (it->is_directory()) {
      if (skipped_folder(relative)) it.disable_recursion_pending();
      continue;
    }
    if (!it->is_regular_file() || skipped_file(it->path())) continue;
    if (it->file_size() > 2 * 1024 * 1024) continue;  // no source file is this large
    std::string text = read_text(it->path());
    if (text.find('\0') != std::string::npos) continue;  // binary
    files.push_back({relative.generic_string(), std::move(text)});
  }
  return files;
}

std::size_t line_of(const std::string& text, std::size_t offset) {
  return 1 + static_cast<std::size_t>(std::count(text.begin(), text.begin() + static_cast<std::ptrdiff_t>(offset), '\n'));
}

}  // namespace

TEST_CASE("design citations: every form of citation is read, and a missing section is caught", "[docs]") {
  const Outline o = outline_of("# Title\n\n## 1. Method\n\n1. first\n2. second\n   3. nested, not an entry\n"
                               "```\n4. in code, not an entry\n```\n## 3. Physics\n## 10. Conventions\n\n5. fifth\n");
  CHECK(o.sections == std::set<int>{1, 3, 10});
  CHECK(o.entries.at(1) == std::set<int>{1, 2});
  CHECK(o.entries.at(10) == std::set<int>{5});

  auto sections = [](const std::string& text) {
    std::vector<std::string> out;
    for (const auto& r : citations_in(text))
      out.push_back(std::to_string(r.section) + (r.entry > 0 ? "/" + r.entry_kind + std::to_string(r.entry) : ""));
    return out;
  };
  using V = std::vector<std::string>;
  CHECK(sections("see " + kDocument + " section 3.") == V{"3"});
  CHECK(sections("(" + kDocument + " sections 1 and 7)") == V{"1", "7"});
  CHECK(sections(kDocument + " sections 4, 5 and 6") == V{"4", "5", "6"});
  CHECK(sections(kDocument + " sections 4, 5, and 6") == V{"4", "5", "6"});
  CHECK(sections("(" + kDocument + " section 1, step 3): the") == V{"1/step3"});
  CHECK(sections("(" + kDocument + " section 10, item 5, after MercuryDPM)") == V{"10/item5"});
  CHECK(sections("(" + kDocument + " section 3 and bench/peers)") == V{"3"});
  CHECK(sections("(" + kDocument + " section 7, issue 5)") == V{"7"});
  CHECK(sections("(" + kDocument + "\n// section 3; Johnson)") == V{"3"});
  CHECK(sections("(" + kDocument + " sections 1\n# and 7): the five") == V{"1", "7"});
  CHECK(sections("the default (" + kDocument + "'s section 3)") == V{"3"});
  CHECK(sections("the guide next to " + kDocument + ", the design document").empty());

  CHECK(citations_in("a\nb\n" + kDocument + " section 2").at(0).line == 3);

  auto problems = [&](const std::string& text) {
    std::vector<std::string> out;
    for (const auto& r : citations_in(text))
      if (auto why = unresolved(r, o); !why.empty()) out.push_back(why);
    return out;
  };
  CHECK(problems(kDocument + " sections 1, 3 and 10").empty());
  CHECK(problems(kDocument + " section 1, step 2 and " + kDocument + " section 10, item 5").empty());
  CHECK(problems(kDocument + " section 11").size() == 1);
  CHECK(problems(kDocument + " sections 3 and 4").size() == 1);
  CHECK(problems(kDocument + " section 1, step 3").size() == 1);
  CHECK(problems(kDocument + " section 10, item 2").size() == 1);
}

TEST_CASE("design citations: every cited section, step and item exists in docs/design.md", "[docs]") {
  const fs::path root(TRIAXCAL_SOURCE_DIR);
  const fs::path document = root / "docs" / "design.md";
  REQUIRE(fs::is_regular_file(document));
  const Outline outline = outline_of(read_text(document));
  for (int s = 1; s <= 10; ++s) {
    INFO("docs/design.md keeps sections 1 to 10 (code cites them by number)");
    CHECK(outline.sections.count(s) == 1);
  }

  const std::vector<SourceFile> files = source_files(root);
  REQUIRE(files.size() > 100);  // the walk found the tree, not an empty folder

  std::vector<std::string> retired, broken;
  std::size_t citations = 0;
  std::set<std::string> citing_files;
  for (const auto& f : files) {
    for (const auto& name : kRetiredNames)
      for (auto at = f.text.find(name); at != std::string::npos; at = f.text.find(name, at + 1))
        retired.push_back(f.path + ":" + std::to_string(line_of(f.text, at)) + ": cites " + name +
                          " (cite " + kDocument + " section N, or section 10, item K)");
    for (const auto& r : citations_in(f.text)) {
      ++citations;
      citing_files.insert(f.path);
      if (auto why = unresolved(r, outline); !why.empty())
        broken.push_back(f.path + ":" + std::to_string(r.line) + ": " + why);
    }
  }

  std::string retired_list, broken_list;
  for (const auto& s : retired) retired_list += s + "\n";
  for (const auto& s : broken) broken_list += s + "\n";
  {
    INFO("citations of documents outside the repository:\n" << retired_list);
    CHECK(retired.empty());
  }
  {
    INFO("citations that docs/design.md does not resolve:\n" << broken_list);
    CHECK(broken.empty());
  }
  // Not vacuous: the sources do cite the document, from many files.
  CHECK(citations >= 40);
  CHECK(citing_files.size() >= 20);
}
