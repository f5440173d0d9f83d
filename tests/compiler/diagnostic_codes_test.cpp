// Stable diagnostic codes (diag/codes.h): well-formed and unique, documented
// in grammar/reference.md's "Diagnostic codes" table exactly as listed, and
// given to every diagnostic the compiler makes, errors an E and warnings a W.
#include <unistd.h>

#include <algorithm>
#include <cctype>
#include <filesystem>
#include <fstream>
#include <map>
#include <regex>
#include <set>
#include <string>
#include <utility>
#include <vector>

#include <fmt/format.h>
#include <gtest/gtest.h>

#include "analysis/representable.h"
#include "backend/interpreter/scene_encoding.h"
#include "diag/codes.h"
#include "diag/diagnostics.h"
#include "driver/compile.h"
#include "driver/view_checks.h"
#include "lower/lower.h"
#include "passes/pipeline.h"
#include "scene_helpers.h"
#include "syntax/includes.h"
#include "syntax/parser.h"

namespace sdfc {
namespace {

namespace fs = std::filesystem;

const std::string kRoot = SDFC_SOURCE_DIR;

// Every diagnostic of the front end and of the checks after it (as compile.cpp
// runs them), as data. The checks after lowering run only when it succeeds.
std::vector<Diagnostic> diagnostics_of(const std::string& source, const std::string& path = "test.sdf",
                                       bool includes_enabled = true) {
  SourceSet sources(SourceFile(path, source));
  Includes includes(sources, kMaxSourceBytes, includes_enabled);
  Diagnostics diags;
  ast::File tree = parse(sources, diags, &includes);
  std::optional<ir::Module> lowered = lower(tree, diags);
  std::vector<Diagnostic> all = diags.all();
  if (!lowered) return all;
  passes::PipelineResult piped = passes::run_pipeline(std::move(*lowered), passes::PipelineOptions{});
  all.insert(all.end(), piped.diagnostics.all().begin(), piped.diagnostics.all().end());
  if (!piped.errors.empty()) return all;
  Diagnostics range, view, encoding;
  analysis::check_representable(piped.module, range);
  all.insert(all.end(), range.all().begin(), range.all().end());
  if (range.has_errors()) return all;
  check_view(piped.module, view);
  all.insert(all.end(), view.all().begin(), view.all().end());
  interp::encode_scene(piped.module, {}, encoding);
  all.insert(all.end(), encoding.all().begin(), encoding.all().end());
  return all;
}

std::string describe(const Diagnostic& d) {
  const char* severity = d.severity == Severity::Error ? "error" : d.severity == Severity::Warning ? "warning" : "note";
  return fmt::format("{} {} '{}'", info(d.code).id, severity, d.message);
}

// An error has an E code, a warning a W code; a note has its diagnostic's.
void expect_classified(const std::vector<Diagnostic>& all, const std::string& where) {
  for (const Diagnostic& d : all) {
    EXPECT_NE(d.code, DiagnosticCode::Unclassified) << where << ": " << describe(d);
    const char letter = info(d.code).id[0];
    if (d.severity == Severity::Error) {
      EXPECT_EQ(letter, 'E') << where << ": " << describe(d);
    }
    if (d.severity == Severity::Warning) {
      EXPECT_EQ(letter, 'W') << where << ": " << describe(d);
    }
  }
}

TEST(DiagnosticCodes, IdsAndNamesAreWellFormedAndUnique) {
  const std::regex id_form("[EW][0-9]{3}");
  std::set<std::string_view> ids, names;
  std::size_t index = 0;
  for (const DiagnosticCodeInfo& c : all_diagnostic_codes()) {
    EXPECT_TRUE(std::regex_match(std::string(c.id), id_form)) << c.id;
    EXPECT_TRUE(ids.insert(c.id).second) << "two codes are " << c.id;
    EXPECT_TRUE(names.insert(c.name).second) << "two codes are named " << c.name;
    EXPECT_FALSE(c.summary.empty()) << c.id;
    EXPECT_EQ(c.summary.find('|'), std::string_view::npos) << c.id << ": '|' would break the reference's table";
    EXPECT_EQ(static_cast<std::size_t>(c.code), index++) << c.id;
    EXPECT_EQ(&info(c.code), &c) << c.id;
    EXPECT_EQ(diagnostic_code_from_id(c.id), c.code) << c.id;
  }
  EXPECT_EQ(info(DiagnosticCode::Unclassified).id, "E000");
  EXPECT_EQ(diagnostic_code_from_id("E999"), std::nullopt);
  EXPECT_GE(ids.size(), 40u);
}

// The compiler's sources, for what the type system cannot check: that each
// code is given with the right severity, and that no code is dead.
std::map<std::string, std::string> compiler_sources() {
  std::map<std::string, std::string> out;
  for (const auto& e : fs::recursive_directory_iterator(kRoot + "/compiler")) {
    const std::string ext = e.path().extension().string();
    if (e.is_regular_file() && (ext == ".cpp" || ext == ".h") && e.path().parent_path().filename() != "diag")
      out[fs::relative(e.path(), kRoot).string()] = test::read_file(e.path().string());
  }
  return out;
}

TEST(DiagnosticCodes, ErrorsGiveECodesAndWarningsWCodes) {
  std::map<std::string_view, const DiagnosticCodeInfo*> by_name;
  for (const DiagnosticCodeInfo& c : all_diagnostic_codes()) by_name[c.name] = &c;
  // `.error(DiagnosticCode::X, ...`; view_checks.cpp's `Limited name(diagnostics, DiagnosticCode::X)` warns.
  const std::regex call(R"(\b(error|warning)\(\s*DiagnosticCode::(\w+))");
  const std::regex limited(R"((?:Limited\s+|,\s*)\w+\(\s*diagnostics,\s*DiagnosticCode::(\w+)\s*\))");
  int calls = 0;
  for (const auto& [path, text] : compiler_sources()) {
    for (std::sregex_iterator it(text.begin(), text.end(), call), end; it != end; ++it, ++calls) {
      const std::string name = (*it)[2];
      ASSERT_TRUE(by_name.count(name)) << path << ": " << name;
      EXPECT_EQ(by_name[name]->id[0], (*it)[1] == "error" ? 'E' : 'W') << path << ": " << (*it)[1] << " with " << name;
      EXPECT_NE(name, "Unclassified") << path << ": name a code of the diagnostic's kind";
    }
    for (std::sregex_iterator it(text.begin(), text.end(), limited), end; it != end; ++it, ++calls)
      EXPECT_EQ(by_name.at((*it)[1].str())->id[0], 'W') << path << ": Limited warns with " << (*it)[1];
  }
  EXPECT_GE(calls, 100);
}

// The codes of the scene language (E1xx to E6xx, W1xx) each name a kind of
// problem that some diagnostic reports.
TEST(DiagnosticCodes, EverySceneCodeIsUsed) {
  std::string all;
  for (const auto& [path, text] : compiler_sources()) all += text;
  auto used = [&](std::string_view name) {
    const std::string use = "DiagnosticCode::" + std::string(name);
    for (std::size_t at = all.find(use); at != std::string::npos; at = all.find(use, at + 1)) {
      const char next = at + use.size() < all.size() ? all[at + use.size()] : ' ';
      if (!std::isalnum(static_cast<unsigned char>(next)) && next != '_') return true;
    }
    return false;
  };
  for (const DiagnosticCodeInfo& c : all_diagnostic_codes()) {
    const char group = c.id[1];
    if (group < '1' || group > '6' || (c.id[0] == 'W' && group != '1')) continue;
    EXPECT_TRUE(used(c.name)) << c.id << " " << c.name << " is never given";
  }
}

// The rows of grammar/reference.md's "## Diagnostic codes" table.
std::vector<std::pair<std::string, std::string>> reference_table() {
  std::ifstream in(kRoot + "/grammar/reference.md");
  std::vector<std::pair<std::string, std::string>> rows;
  const std::regex row(R"(\|\s*`?([EW][0-9]{3})`?\s*\|\s*`?(\w+)`?\s*\|.*\|\s*)");
  bool inside = false, header = false;
  for (std::string line; std::getline(in, line);) {
    if (line.rfind("## ", 0) == 0) inside = line == "## Diagnostic codes";
    if (!inside || line.empty() || line[0] != '|') continue;
    if (line.rfind("| Code | Name | Meaning |", 0) == 0) {
      header = true;
      continue;
    }
    if (line.rfind("|---", 0) == 0) continue;
    std::smatch m;
    EXPECT_TRUE(std::regex_match(line, m, row)) << "not a row of the codes table: " << line;
    if (!m.empty()) rows.emplace_back(m[1], m[2]);
  }
  EXPECT_TRUE(header) << "grammar/reference.md has no '## Diagnostic codes' table with '| Code | Name | Meaning |'";
  return rows;
}

TEST(DiagnosticCodes, ReferenceTableListsExactlyTheCodesInOrder) {
  const auto rows = reference_table();
  std::vector<std::pair<std::string, std::string>> codes;
  for (const DiagnosticCodeInfo& c : all_diagnostic_codes()) codes.emplace_back(c.id, c.name);
  std::set<std::pair<std::string, std::string>> documented(rows.begin(), rows.end()), defined(codes.begin(), codes.end());
  for (const auto& c : codes) EXPECT_TRUE(documented.count(c)) << c.first << " " << c.second << " is not in the reference's table";
  for (const auto& r : rows) EXPECT_TRUE(defined.count(r)) << r.first << " " << r.second << " in the reference is no code in diag/codes.h";
  EXPECT_EQ(documented.size(), rows.size()) << "a code is listed twice in the reference";
  EXPECT_EQ(rows, codes) << "the reference's table is not in diag/codes.h's order";
}

TEST(DiagnosticCodes, EveryDiagnosticOfTheBadSceneCorpusHasACode) {
  int files = 0;
  for (const auto& e : fs::directory_iterator(kRoot + "/tests/compiler/diagnostics")) {
    if (e.path().extension() != ".sdf") continue;
    const std::string rel = "tests/compiler/diagnostics/" + e.path().filename().string();
    const std::vector<Diagnostic> all = diagnostics_of(test::read_file(e.path().string()), rel);
    EXPECT_FALSE(all.empty()) << rel;
    expect_classified(all, rel);
    ++files;
  }
  EXPECT_GE(files, 5);
}

// Scenes of many kinds of mistake beyond the corpus: still each one coded.
TEST(DiagnosticCodes, DiagnosticsOfManyBadScenesHaveCodes) {
  const char* scenes[] = {
      "sphere { radius 1 }\n@\n\"open\n",
      "let a = \nlet b = a a\nsphere { radius b; position 1 }\n",
      "shape s(r = 1, r) { sphere { radius r } }\ns { }\ns { r 2 3 }\n",
      "param p { default 1; min 0; max 2 }\nbox { size p 1 1; rounding p }\nsphere { radius 1 / (p - 1) }\n",
      "union sphere { }\ncamera { position 0 0 0; target 0 0 0 }\ncamera { }\nrender { epsilon 1; max_distance 1 }\n",
      "sphere { blend chamfer 0.1 }\nsubtract box { blend smooth 0 }\ngroup { }\nsphere { mirror x x; twist 1 w }\n",
      "material m { diffuse 1 1 1 }\nmaterial m { }\nsphere { material n; repeat_polar 2.5; displace 1 0 }\n",
      "sphere { radius sqrt(-1) + clamp(1, 2, 1) + foo(1) + sin + pi(2) }\n",
      "sphere { radius 1 }\nlight { }\n}\ngroup { camera { } }\n",
      "sphere { position 1e30 0 0 }\n",
  };
  for (const char* scene : scenes) expect_classified(diagnostics_of(scene), scene);
}

const Diagnostic* first(const std::vector<Diagnostic>& all) { return all.empty() ? nullptr : &all.front(); }

TEST(DiagnosticCodes, EachKindOfMistakeHasItsCode) {
  struct Case {
    const char* source;
    DiagnosticCode code;
  };
  const Case cases[] = {
      {"sphere { radus 1 }", DiagnosticCode::UnknownProperty},
      {"spher { }", DiagnosticCode::UnknownBlock},
      {"include \"lib.sdf\nsphere { }", DiagnosticCode::UnterminatedString},
      {"sphere { radius 1.5x }", DiagnosticCode::InvalidNumber},
      {"sphere { radius 1e999 }", DiagnosticCode::NumberOutOfRange},
      {"sphere {\n  radius 1\n", DiagnosticCode::UnclosedBlock},
      {"sphere { }\n}\n", DiagnosticCode::UnmatchedCloseBrace},
      {"sphere { radius -1 }", DiagnosticCode::ValueOutOfRange},
      {"sphere { radius 1 / 0 }", DiagnosticCode::DivisionByZero},
      {"sphere { radius size }", DiagnosticCode::UnknownName},
      {"box { size 1 1 }", DiagnosticCode::WrongValueCount},
      {"sphere { material red }", DiagnosticCode::UnknownMaterial},
      {"let a = 1\nlet a = 2\nsphere { }", DiagnosticCode::DuplicateDefinition},
      {"camera { }", DiagnosticCode::NoObjects},
      {"shape s { s { } }\ns { }", DiagnosticCode::RecursiveShape},
  };
  for (const Case& c : cases) {
    const std::vector<Diagnostic> all = diagnostics_of(c.source);
    ASSERT_NE(first(all), nullptr) << c.source;
    EXPECT_EQ(info(first(all)->code).id, info(c.code).id) << c.source << "\n" << describe(*first(all));
    EXPECT_EQ(first(all)->severity, Severity::Error) << c.source;
  }
}

TEST(DiagnosticCodes, WarningsHaveTheirCodes) {
  const std::vector<Diagnostic> unused = diagnostics_of("material red { }\nsphere { }");
  ASSERT_EQ(unused.size(), 1u);
  EXPECT_EQ(unused[0].severity, Severity::Warning);
  EXPECT_EQ(unused[0].code, DiagnosticCode::UnusedMaterial);

  const std::vector<Diagnostic> inside = diagnostics_of("camera { position 0 0 0; target 0 0 1 }\nsphere { radius 2 }");
  auto camera = std::find_if(inside.begin(), inside.end(), [](const Diagnostic& d) { return d.code == DiagnosticCode::CameraInsideObject; });
  ASSERT_NE(camera, inside.end());
  EXPECT_EQ(camera->severity, Severity::Warning);
}

TEST(DiagnosticCodes, NotesShareTheCodeOfTheirDiagnostic) {
  const std::vector<Diagnostic> all = diagnostics_of("sphere {\n radius 1\n radius 2\n}");
  ASSERT_EQ(all.size(), 2u);
  EXPECT_EQ(all[0].severity, Severity::Error);
  EXPECT_EQ(all[0].code, DiagnosticCode::DuplicateProperty);
  EXPECT_EQ(all[1].severity, Severity::Note);
  EXPECT_EQ(all[1].code, DiagnosticCode::DuplicateProperty);
}

using DiagnosticCodesOfIncludes = test::ScratchDirTest;

TEST_F(DiagnosticCodesOfIncludes, MissingFileCycleAndNoIncludes) {
  write("scene.sdf", "include \"missing.sdf\"\nsphere { }\n");
  std::vector<Diagnostic> all = diagnostics_of(test::read_file(path("scene.sdf")), path("scene.sdf"));
  ASSERT_FALSE(all.empty());
  EXPECT_EQ(all[0].code, DiagnosticCode::IncludeNotFound) << describe(all[0]);

  write("a.sdf", "include \"b.sdf\"\nsphere { }\n");
  write("b.sdf", "include \"a.sdf\"\n");
  all = diagnostics_of(test::read_file(path("a.sdf")), path("a.sdf"));
  ASSERT_FALSE(all.empty());
  EXPECT_EQ(all[0].code, DiagnosticCode::IncludeCycle) << describe(all[0]);
  expect_classified(all, "a cycle");

  all = diagnostics_of("include \"b.sdf\"\nsphere { }\n", path("a.sdf"), /*includes_enabled=*/false);
  ASSERT_FALSE(all.empty());
  EXPECT_EQ(all[0].code, DiagnosticCode::IncludeUnavailable) << describe(all[0]);
}

}  // namespace
}  // namespace sdfc
