#include "corpus/corpus_summary.h"

#include <nlohmann/json.hpp>

#include <cstdio>
#include <filesystem>
#include <fstream>
#include <sstream>
#include <stdexcept>

#include "core/atomic_file.h"
#include "experiment/pipeline.h"
#include "report/text_format.h"

namespace graspsim {
namespace {

namespace fs = std::filesystem;
using nlohmann::json;

json ReadJson(const std::string& path) {
  std::ifstream in(path);
  if (!in) throw std::runtime_error(path + ": cannot be read");
  try {
    return json::parse(in);
  } catch (const json::exception& e) {
    throw std::runtime_error(path + ": not JSON (" + e.what() + ")");
  }
}

// A fraction as a percentage, "n/a" when it is null (nothing measured).
std::string Percent(const json& f) { return f.is_null() ? "n/a" : Fixed(100.0 * f.get<double>(), 0) + "%"; }

// a / b, null when b is 0.
json Ratio(int a, int b) { return b > 0 ? json(static_cast<double>(a) / b) : json(nullptr); }

// A row's confusion counts: stable & held, stable & not held, unstable & held, unstable & not held.
std::string MatrixCells(int sh, int sd, int uh, int ud) {
  return std::to_string(sh) + " | " + std::to_string(sd) + " | " + std::to_string(uh) + " | " + std::to_string(ud) +
         " | " + FixedRatio(sh, sh + sd, 2) + " | " + FixedRatio(sh, sh + uh, 2);
}

// The row of one object, from its results.json.
json Row(const ManifestEntry& e, const json& results) {
  const json& s = results.at("summary");
  const json& t = results.at("timing");
  return {{"name", e.name},
          {"mesh", e.mesh},
          {"status", "ok"},
          {"mass", results.at("object").at("mass")},
          {"geometry", results.at("object").value("geometry", "convex parts")},
          {"dynamics", results.at("parameters").at("dynamics")},
          {"generated", s.at("generated")},
          {"analysed", s.at("analysed")},
          {"G", s.at("G")},
          {"stable", s.at("stable")},
          {"QS", s.at("QS")},
          {"QS_held", s.at("QS_held")},
          {"QS_success", s.at("QS_success")},
          {"dynamics_checked", s.at("dynamics_checked")},
          {"dynamics_held", s.at("dynamics_held")},
          {"G_success", s.at("G_success")},
          {"confusion", s.at("confusion")},
          {"outcomes", s.at("outcomes")},
          {"timing", {{"qs_seconds", t.at("qs_seconds")}, {"dyn_seconds", t.at("dyn_seconds")}}}};
}

}  // namespace

std::vector<std::string> MissingObjects(const Manifest& manifest, const std::string& dir) {
  std::vector<std::string> out;
  std::error_code ec;
  for (const ManifestEntry& e : manifest.entries)
    if (!fs::exists(dir + "/" + e.name + "/results.json", ec) && !fs::exists(dir + "/" + e.name + "/error.json", ec))
      out.push_back(e.name);
  return out;
}

CorpusTotals WriteCorpusSummary(const Manifest& manifest, const std::string& dir, const std::string& template_path) {
  const std::vector<std::string> missing = MissingObjects(manifest, dir);
  if (!missing.empty())
    throw std::runtime_error(dir + "/" + missing[0] + ": no results.json or error.json (" +
                             std::to_string(missing.size()) + " objects not run)");
  CorpusTotals totals;
  json rows = json::array();
  int sh = 0, sd = 0, uh = 0, ud = 0;
  double qs_seconds = 0.0, dyn_seconds = 0.0;
  std::string dynamics = "none";
  for (const ManifestEntry& e : manifest.entries) {
    totals.objects++;
    const std::string object_dir = dir + "/" + e.name;
    std::error_code ec;
    if (fs::exists(object_dir + "/error.json", ec)) {
      const json err = ReadJson(object_dir + "/error.json");
      rows.push_back({{"name", e.name}, {"mesh", e.mesh}, {"status", "failed"}, {"message", err.at("message")}});
      totals.failed++;
      continue;
    }
    const std::string path = object_dir + "/results.json";
    json row;
    try {
      row = Row(e, ReadJson(path));
    } catch (const json::exception& ex) {
      throw std::runtime_error(path + ": not a results file (" + ex.what() + ")");
    }
    totals.touching += row["G"].get<int>();
    totals.stable += row["stable"].get<int>();
    totals.ranked += row["QS"].get<int>();
    totals.ranked_held += row["QS_held"].get<int>();
    totals.checked += row["dynamics_checked"].get<int>();
    totals.held += row["dynamics_held"].get<int>();
    const json& c = row["confusion"];
    sh += c["stable_held"].get<int>();
    sd += c["stable_not_held"].get<int>();
    uh += c["unstable_held"].get<int>();
    ud += c["unstable_not_held"].get<int>();
    qs_seconds += row["timing"]["qs_seconds"].get<double>();
    dyn_seconds += row["timing"]["dyn_seconds"].get<double>();
    dynamics = row["dynamics"].get<std::string>();
    rows.push_back(row);
  }
  const int loaded = totals.objects - totals.failed;
  const json confusion = {{"stable_held", sh}, {"stable_not_held", sd}, {"unstable_held", uh},
                          {"unstable_not_held", ud}, {"precision", Ratio(sh, sh + sd)}, {"recall", Ratio(sh, sh + uh)}};
  const json jtotals = {{"objects", totals.objects}, {"loaded", loaded}, {"failed", totals.failed},
                        {"G", totals.touching}, {"stable", totals.stable}, {"QS", totals.ranked},
                        {"QS_held", totals.ranked_held},
                        {"QS_success", totals.checked > 0 ? Ratio(totals.ranked_held, totals.ranked) : json(nullptr)},
                        {"dynamics_checked", totals.checked}, {"dynamics_held", totals.held},
                        {"G_success", Ratio(totals.held, totals.checked)}, {"confusion", confusion},
                        {"timing", {{"qs_seconds", qs_seconds}, {"dyn_seconds", dyn_seconds}}}};
  const json out = {{"software", {{"name", "graspsim"}, {"version", GRASPSIM_VERSION}}},
                    {"corpus", {{"name", manifest.name}, {"manifest", manifest.path}, {"template", template_path}}},
                    {"objects", rows},
                    {"totals", jtotals}};

  // The objects' results.json name the run's dynamics mode; read back through its name table.
  PipelineOptions::DynamicsMode mode = PipelineOptions::DynamicsMode::kNone;
  StringToOption(dynamics, &mode);
  const bool with_dynamics = mode != PipelineOptions::DynamicsMode::kNone;
  const bool dynamics_all = mode == PipelineOptions::DynamicsMode::kAll;
  std::ostringstream md;
  md << "# Corpus " << manifest.name << ": " << totals.objects << " objects, " << loaded << " loaded, "
     << totals.failed << " failed\n\n"
     << "Manifest `" << manifest.path << "`, hand and parameters from `" << template_path << "`, dynamics "
     << dynamics << ". #G: candidates whose approach touched the object; %G-S: share of them held in the "
        "dynamic check; #QS: best stable candidates by quasistatic quality; %QS-S: share of those held; "
        "QS-time: wall time of the quasistatic stage.\n\n"
     << "| object | #G | %G-S | #QS | %QS-S | QS-time | dynamics time | stable |\n|---|---|---|---|---|---|---|---|\n";
  for (const json& r : rows) {
    if (r["status"] != "ok") continue;
    const int ranked = r["QS"].get<int>(), checked = r["dynamics_checked"].get<int>();
    md << "| " << r["name"].get<std::string>() << " | " << r["G"].get<int>() << " | "
       << (dynamics_all ? Percent(r["G_success"]) : "n/a") << " | " << ranked << " | "
       << (ranked > 0 && checked > 0 ? Percent(r["QS_success"]) : "n/a") << " | "
       << Fixed(r["timing"]["qs_seconds"].get<double>(), 2) << " s | "
       << Fixed(r["timing"]["dyn_seconds"].get<double>(), 1) << " s | " << r["stable"].get<int>() << " |\n";
  }
  md << "| **all " << loaded << "** | " << totals.touching << " | "
     << (dynamics_all ? Percent(Ratio(totals.held, totals.checked)) : "n/a") << " | " << totals.ranked << " | "
     << (with_dynamics && totals.ranked > 0 ? Percent(Ratio(totals.ranked_held, totals.ranked)) : "n/a") << " | "
     << Fixed(qs_seconds, 2) << " s | " << Fixed(dyn_seconds, 1) << " s | " << totals.stable << " |\n";
  if (with_dynamics) {
    md << "\n## Quasistatic verdict against the dynamic one (all candidates with both)\n\n"
       << "| object | stable & held | stable & not held | unstable & held | unstable & not held | precision | recall |\n"
       << "|---|---|---|---|---|---|---|\n";
    for (const json& r : rows) {
      if (r["status"] != "ok") continue;
      const json& c = r["confusion"];
      md << "| " << r["name"].get<std::string>() << " | "
         << MatrixCells(c["stable_held"].get<int>(), c["stable_not_held"].get<int>(), c["unstable_held"].get<int>(),
                        c["unstable_not_held"].get<int>())
         << " |\n";
    }
    md << "| **all** | " << MatrixCells(sh, sd, uh, ud) << " |\n";
  }
  if (totals.failed > 0) {
    md << "\n## Objects that failed to load\n\n";
    for (const json& r : rows)
      if (r["status"] == "failed") md << "- " << r["name"].get<std::string>() << ": " << r["message"].get<std::string>() << "\n";
  }
  WriteFileAtomic(dir + "/summary.json", out.dump(1) + "\n");
  WriteFileAtomic(dir + "/summary.md", md.str());
  return totals;
}

}  // namespace graspsim
