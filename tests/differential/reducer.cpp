#include "reducer.h"

#include <algorithm>
#include <cmath>
#include <vector>

#include <fmt/format.h>

#include "diag/diagnostics.h"
#include "syntax/parser.h"

namespace sdfc::differential {
namespace {

// One edit: replace text[begin, end) with `with`.
struct Edit {
  std::uint32_t begin = 0, end = 0;
  std::string with;
};

// Through a following ';' and spaces, so that dropping `a 1; b 2` leaves `b 2`.
std::uint32_t past_separator(const std::string& text, std::uint32_t end) {
  std::uint32_t i = end;
  while (i < text.size() && (text[i] == ' ' || text[i] == '\t')) ++i;
  if (i < text.size() && text[i] == ';') return i + 1;
  return end;
}

std::vector<std::string> rounder(double v) {
  std::vector<std::string> out;
  if (v == 0) return out;  // simplest already: never back to 1
  out.push_back("0");
  if (v != 1) out.push_back("1");
  for (int digits = 1; digits <= 3; ++digits) {
    std::string s = fmt::format("{:.{}g}", v, digits);
    if (std::stod(s) != v) out.push_back(s);
  }
  return out;
}

void values_edits(const std::string& text, const std::vector<ast::Value>& values, std::vector<Edit>& edits) {
  for (const ast::Value& v : values)
    if (v.kind == ast::Value::Kind::Number)
      for (const std::string& r : rounder(v.number)) edits.push_back({v.span.begin, v.span.end, r});
    else if (v.kind == ast::Value::Kind::Expression)
      edits.push_back({v.span.begin, v.span.end, "1"});  // an expression to a number
  (void)text;
}

void property_edits(const std::string& text, const std::vector<ast::Property>& properties, std::vector<Edit>& drops,
                    std::vector<Edit>& numbers) {
  for (const ast::Property& p : properties) {
    drops.push_back({p.span.begin, past_separator(text, p.span.end), ""});
    values_edits(text, p.values, numbers);
  }
}

void block_edits(const std::string& text, const ast::Block& b, std::vector<Edit>& blocks, std::vector<Edit>& drops,
                 std::vector<Edit>& numbers) {
  const std::uint32_t begin = b.combine ? b.combine_span.begin : b.keyword_span.begin;
  blocks.push_back({begin, b.span.end, ""});
  if (b.combine) blocks.push_back({b.combine_span.begin, b.keyword_span.begin, ""});  // subtract x -> x
  property_edits(text, b.properties, drops, numbers);
  for (const ast::Block& child : b.blocks) block_edits(text, child, blocks, drops, numbers);
}

// Every single step from `text`, the largest first: blocks, then
// properties, then numbers.
std::vector<Edit> candidate_edits(const std::string& text) {
  SourceFile file("reduce.sdf", text);
  Diagnostics diagnostics;
  const ast::File tree = parse(file, diagnostics);
  std::vector<Edit> blocks, drops, numbers;
  for (const ast::Shape& s : tree.shapes) block_edits(text, s.body, blocks, drops, numbers);
  for (const ast::Let& l : tree.lets) {
    drops.push_back({l.span.begin, l.span.end, ""});
    values_edits(text, l.values, numbers);
  }
  property_edits(text, tree.properties, drops, numbers);
  for (const ast::Block& b : tree.blocks) block_edits(text, b, blocks, drops, numbers);
  std::vector<Edit> all;
  for (auto* list : {&blocks, &drops, &numbers}) all.insert(all.end(), list->begin(), list->end());
  return all;
}

std::string with_edit(const std::string& text, const Edit& e) {
  return text.substr(0, e.begin) + e.with + text.substr(e.end);
}

// Blank lines left by the edits.
std::string tidy(const std::string& text) {
  std::string out;
  bool blank = false;
  std::size_t start = 0;
  while (start < text.size()) {
    std::size_t end = text.find('\n', start);
    if (end == std::string::npos) end = text.size();
    std::string line = text.substr(start, end - start);
    bool empty = line.find_first_not_of(" \t") == std::string::npos;
    if (!(empty && blank)) out += line + "\n";
    blank = empty;
    start = end + 1;
  }
  return out;
}

}  // namespace

Reduction reduce_scene(const std::string& scene, const std::function<bool(const std::string&)>& still_fails, int max_attempts) {
  Reduction r{scene};
  if (!still_fails(scene)) return r;
  bool progress = true;
  while (progress && r.attempts < max_attempts) {
    progress = false;
    for (const Edit& e : candidate_edits(r.scene)) {
      if (r.attempts >= max_attempts) break;
      const std::string smaller = tidy(with_edit(r.scene, e));
      if (smaller == r.scene || smaller.size() > r.scene.size() + 2) continue;
      ++r.attempts;
      if (still_fails(smaller)) {
        r.scene = smaller;
        ++r.accepted;
        progress = true;
        break;  // the spans moved: take the new tree's edits
      }
    }
  }
  return r;
}

}  // namespace sdfc::differential
