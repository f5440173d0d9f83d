// sdfc-difftest: the differential tester as one command (README, Tests).
//   sdfc-difftest --seeds 0-10000 [--out DIR] [--reduce] [--json F] [--csv F]
//   sdfc-difftest --seed 17 --reduce           reproduce one seed, and shrink it
//   sdfc-difftest --file scene.sdf [--param NAME=VALUE ...] [--reduce]
// Each scene (scene_generator.h, or the file) runs in every form against the
// reference (differential.h). Failing scenes go to DIR (default
// differential-failures/) as seed-N.sdf, reduced ones as seed-N.reduced.sdf.
// Prints progress and the agreement table; exits 1 when any scene failed.
#include <algorithm>
#include <chrono>
#include <cstdio>
#include <filesystem>
#include <fstream>
#include <map>
#include <sstream>
#include <string>

#include <CLI/CLI.hpp>
#include <fmt/format.h>
#include <nlohmann/json.hpp>

#include "differential.h"
#include "reducer.h"
#include "scene_generator.h"

namespace fs = std::filesystem;
using namespace sdfc::differential;

namespace {

struct FormTotals {
  double max_difference = 0, max_field_error = 0, max_scaled = 0, max_image_off = 0, max_image_exhausted = 0;
  std::size_t points = 0, field_failures = 0, normal_failures = 0, normals = 0, material_failures = 0, materials = 0;
  std::size_t scenes_failed = 0;
};

void write_text(const fs::path& path, const std::string& text) {
  fs::create_directories(path.parent_path());
  std::ofstream(path) << text;
}

std::string header(const std::string& how, const std::vector<std::string>& params, const Outcome& outcome) {
  std::string h = "# " + how;
  for (const std::string& p : params) h += " --param " + p;
  h += "\n";
  for (const std::string& f : outcome.failures) h += "# " + f + "\n";
  if (!outcome.compiled) {
    std::istringstream lines(outcome.compile_error);
    for (std::string line; std::getline(lines, line);) h += "# " + line + "\n";
  }
  return h;
}

}  // namespace

int main(int argc, char** argv) {
  CLI::App app{"sdfc-difftest: generated scenes in every form against the CPU reference"};
  std::string seeds = "0-99", file, out_dir = "differential-failures", json_path, csv_path, image_dir;
  std::int64_t seed = -1;
  std::vector<std::string> params;
  bool reduce = false;
  double invalid_share = 0;
  app.add_option("--seeds", seeds, "a range A-B of generator seeds (B excluded)")->capture_default_str();
  app.add_option("--seed", seed, "one seed (reproduce it)");
  app.add_option("--file", file, "a scene file instead of generated scenes");
  app.add_option("--param", params, "NAME=VALUE for --file's live params (repeatable)");
  app.add_option("--out", out_dir, "where failing scenes are written")->capture_default_str();
  app.add_flag("--reduce", reduce, "shrink each failing scene to a minimal one that still fails");
  app.add_option("--invalid-share", invalid_share, "share of deliberately invalid scenes (checked for a diagnostic, never an internal error)");
  app.add_option("--json", json_path, "write the agreement table as JSON");
  app.add_option("--csv", csv_path, "write the agreement table as CSV");
  app.add_option("--images", image_dir,
                 "write each scene's pictures there: every form's normal view, the reference's, and the pixels off (magenta; out of steps, not compared: yellow)");
  CLI11_PARSE(app, argc, argv);

  struct Job {
    std::string name, source;
    std::vector<std::string> params;
    std::string how;
    bool meant_valid = true;
  };
  std::vector<Job> jobs;
  if (!file.empty()) {
    std::ifstream in(file);
    if (!in) {
      std::fprintf(stderr, "sdfc-difftest: cannot read %s\n", file.c_str());
      return 2;
    }
    std::stringstream text;
    text << in.rdbuf();
    jobs.push_back({fs::path(file).stem().string(), text.str(), params, "sdfc-difftest --file " + file});
  } else {
    std::uint64_t first = 0, last = 0;
    if (seed >= 0) {
      first = std::uint64_t(seed), last = first + 1;
    } else if (std::sscanf(seeds.c_str(), "%llu-%llu", reinterpret_cast<unsigned long long*>(&first),
                           reinterpret_cast<unsigned long long*>(&last)) != 2 || last <= first) {
      std::fprintf(stderr, "sdfc-difftest: --seeds takes A-B with A < B (got '%s')\n", seeds.c_str());
      return 2;
    }
    for (std::uint64_t s = first; s < last; ++s) {
      GeneratedScene g = generate_scene(s, {.invalid_share = invalid_share});
      jobs.push_back({fmt::format("seed-{}", s), g.source, parameter_bindings(g), fmt::format("sdfc-difftest --seed {}", s),
                      g.meant_valid});
    }
  }

  const auto start = std::chrono::steady_clock::now();
  std::map<std::string, FormTotals> forms;
  std::map<std::string, double> pairs;
  std::size_t failed = 0, ran = 0, invalid = 0, invalid_ok = 0;
  for (std::size_t j = 0; j < jobs.size(); ++j) {
    const Job& job = jobs[j];
    if (!job.meant_valid) {
      ++invalid;
      Outcome o = run_scene(job.source, job.params, {.images = false});
      // A deliberately broken scene must be refused with a diagnostic.
      bool ok = !o.compiled && o.compile_error.find("error:") != std::string::npos &&
                o.compile_error.find("internal compiler error") == std::string::npos;
      invalid_ok += ok;
      if (!ok) {
        ++failed;
        write_text(fs::path(out_dir) / (job.name + ".invalid.sdf"), header(job.how, job.params, o) + job.source);
        std::printf("%s: a broken scene was not refused with a diagnostic\n", job.name.c_str());
      }
      continue;
    }
    Outcome outcome =
        run_scene(job.source, job.params, {.image_dir = image_dir.empty() ? "" : (fs::path(image_dir) / job.name).string()});
    ++ran;
    for (const FormReport& r : outcome.forms) {
      FormTotals& t = forms[r.form];
      t.max_difference = std::max(t.max_difference, r.max_difference);
      t.max_field_error = std::max(t.max_field_error, r.max_field_error);
      t.max_scaled = std::max(t.max_scaled, r.max_field_error_scaled);
      t.max_image_off = std::max(t.max_image_off, r.image_off_fraction);
      t.max_image_exhausted = std::max(t.max_image_exhausted, r.image_exhausted_fraction);
      t.points += r.points, t.field_failures += r.field_failures, t.normal_failures += r.normal_failures;
      t.normals += r.normals_checked, t.material_failures += r.material_failures, t.materials += r.materials_checked;
      t.scenes_failed += r.field_failures + r.normal_failures + r.material_failures > 0 || r.image_off_fraction > kImageOffFraction;
    }
    for (const auto& [pair, diff] : outcome.pair_max_difference) pairs[pair] = std::max(pairs[pair], diff);
    if (!outcome.ok()) {
      ++failed;
      const fs::path path = fs::path(out_dir) / (job.name + ".sdf");
      write_text(path, header(job.how, job.params, outcome) + job.source);
      std::printf("%s FAILED (%s):\n", job.name.c_str(), path.c_str());
      for (const std::string& f : outcome.failures) std::printf("  %s\n", f.c_str());
      if (!outcome.compiled) std::printf("  %s", outcome.compile_error.c_str());
      if (reduce) {
        // The same bug: it still compiles, still fails, and fails only in
        // (form, kind)s that failed before -- a step that makes -O0 fail too
        // has found another bug, not shrunk this one.
        const std::set<std::string> seen = outcome.signature();
        auto still_fails = [&](const std::string& text) {
          Outcome o = run_scene(text, job.params);
          if (!o.compiled || o.failures.empty()) return false;
          const std::set<std::string> now = o.signature();
          return !now.empty() && std::includes(seen.begin(), seen.end(), now.begin(), now.end());
        };
        Reduction r = reduce_scene(job.source, still_fails, 400);
        const fs::path reduced = fs::path(out_dir) / (job.name + ".reduced.sdf");
        write_text(reduced, header(job.how + " (reduced)", job.params, run_scene(r.scene, job.params)) + r.scene);
        std::printf("  reduced to %zu bytes from %zu (%d of %d steps kept): %s\n", r.scene.size(), job.source.size(),
                    r.accepted, r.attempts, reduced.c_str());
      }
    }
    if ((j + 1) % 10 == 0 || j + 1 == jobs.size()) {
      const double minutes = std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count() / 60;
      std::fprintf(stderr, "[%zu/%zu] %zu failed, %.1f scenes a minute\n", j + 1, jobs.size(), failed, (j + 1) / minutes);
    }
  }
  const double seconds = std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();

  std::printf("\n%zu scenes in %.0f s (%.1f a minute), %zu failed; %zu invalid scenes, %zu refused with a diagnostic\n",
              ran + invalid, seconds, (ran + invalid) / (seconds / 60), failed, invalid, invalid_ok);
  std::printf("%-10s %12s %12s %10s %10s %14s %14s %10s %10s\n", "form", "max|d-ref|", "beyond nbhd", "of tol.", "points off",
              "normals off", "materials off", "image off", "no steps");
  nlohmann::json table = {{"scenes", ran}, {"failed", failed}, {"seconds", seconds}, {"invalid", invalid},
                          {"invalid_refused", invalid_ok}};
  std::ofstream csv;
  if (!csv_path.empty()) {
    csv.open(csv_path);
    csv << "form,max_difference,max_field_error,max_of_tolerance,points,field_failures,normals_checked,normal_failures,materials_checked,"
           "material_failures,max_image_off_fraction,max_image_exhausted_fraction,scenes_failed\n";
  }
  for (const auto& [form, t] : forms) {
    std::printf("%-10s %12.3g %12.3g %10.3g %10zu %7zu/%-6zu %7zu/%-6zu %9.2f%% %9.2f%%\n", form.c_str(), t.max_difference,
                t.max_field_error, t.max_scaled, t.field_failures, t.normal_failures, t.normals, t.material_failures, t.materials,
                100 * t.max_image_off, 100 * t.max_image_exhausted);
    table["forms"][form] = {{"max_difference", t.max_difference}, {"max_field_error", t.max_field_error}, {"max_of_tolerance", t.max_scaled}, {"points", t.points},
                            {"field_failures", t.field_failures}, {"normals_checked", t.normals},
                            {"normal_failures", t.normal_failures}, {"materials_checked", t.materials},
                            {"material_failures", t.material_failures}, {"max_image_off_fraction", t.max_image_off},
                            {"max_image_exhausted_fraction", t.max_image_exhausted}, {"scenes_failed", t.scenes_failed}};
    if (csv.is_open())
      csv << fmt::format("{},{},{},{},{},{},{},{},{},{},{},{},{}\n", form, t.max_difference, t.max_field_error, t.max_scaled, t.points,
                         t.field_failures, t.normals, t.normal_failures, t.materials, t.material_failures, t.max_image_off,
                         t.max_image_exhausted, t.scenes_failed);
  }
  for (const auto& [pair, diff] : pairs) {
    std::printf("%-22s max |d_a - d_b| %.3g\n", pair.c_str(), diff);
    table["pairs"][pair] = diff;
  }
  if (!json_path.empty()) std::ofstream(json_path) << table.dump(2) << "\n";
  return failed == 0 ? 0 : 1;
}
