#include "corpus/manifest.h"

#include <algorithm>
#include <cctype>
#include <cmath>
#include <cstdio>
#include <filesystem>
#include <fstream>
#include <set>
#include <sstream>

#include "core/csv.h"
#include "core/error.h"

namespace graspsim {
namespace {

namespace fs = std::filesystem;

bool ValidName(const std::string& name) {
  if (name.empty() || name == "." || name == "..") return false;
  return std::all_of(name.begin(), name.end(), [](char c) {
    return std::isalnum(static_cast<unsigned char>(c)) || c == '_' || c == '-' || c == '.';
  });
}

// A positive finite number, or InputError naming the column.
double Positive(const std::string& text, const std::string& column, const std::string& path, int line) {
  size_t used = 0;
  double v = 0.0;
  try {
    v = std::stod(text, &used);
  } catch (const std::exception&) {
    used = 0;
  }
  if (used != text.size() || text.empty() || !std::isfinite(v) || !(v > 0.0))
    throw InputError(path, column + " '" + text + "' is not a positive number", line);
  return v;
}

std::string CorpusName(const fs::path& dir) {
  const fs::path abs = fs::absolute(dir).lexically_normal();
  std::string name = abs.filename().string();
  if (name.empty()) name = abs.parent_path().filename().string();
  return ValidName(name) ? name : "corpus";
}

void CheckUnique(const Manifest& m) {
  std::set<std::string> seen;
  for (const ManifestEntry& e : m.entries)
    if (!seen.insert(e.name).second)
      throw InputError(m.path, "object name '" + e.name + "' appears twice", e.line > 0 ? e.line : -1);
}

}  // namespace

Manifest LoadManifest(const std::string& path, double default_density) {
  std::error_code ec;
  if (!fs::is_regular_file(path, ec)) throw InputError(path, "manifest not found (or not a file)");
  std::ifstream in(path);
  if (!in) throw InputError(path, "manifest cannot be read");
  Manifest m;
  m.path = path;
  const fs::path folder = fs::path(path).parent_path();
  m.name = CorpusName(folder.empty() ? fs::path(".") : folder);
  std::vector<std::string> columns;
  int name_col = -1, mesh_col = -1, mass_col = -1, density_col = -1, poses_col = -1;
  std::string raw;
  for (int line = 1; std::getline(in, raw); ++line) {
    const std::string text = Trim(raw);
    if (text.empty() || text[0] == '#') continue;
    const std::vector<std::string> cells = SplitCsvLine(text);
    if (columns.empty()) {
      columns = cells;
      for (size_t i = 0; i < cells.size(); ++i) {
        int* slot = cells[i] == "name"    ? &name_col
                    : cells[i] == "mesh"    ? &mesh_col
                    : cells[i] == "mass"    ? &mass_col
                    : cells[i] == "density" ? &density_col
                    : cells[i] == "poses"   ? &poses_col
                                            : nullptr;
        if (!slot) throw InputError(path, "unknown column '" + cells[i] + "' (name, mesh, mass, density, poses)", line);
        if (*slot >= 0) throw InputError(path, "column '" + cells[i] + "' given twice", line);
        *slot = static_cast<int>(i);
      }
      if (name_col < 0 || mesh_col < 0)
        throw InputError(path, "the header must name the columns name and mesh (and mass or density)", line);
      continue;
    }
    if (cells.size() != columns.size())
      throw InputError(path, std::to_string(cells.size()) + " fields, the header has " +
                                 std::to_string(columns.size()), line);
    ManifestEntry e;
    e.line = line;
    e.name = cells[name_col];
    if (!ValidName(e.name))
      throw InputError(path, "object name '" + e.name + "' is empty or has characters other than letters, digits, _ - .",
                       line);
    if (cells[mesh_col].empty()) throw InputError(path, "object '" + e.name + "' has no mesh", line);
    e.mesh = (folder / cells[mesh_col]).string();
    if (mass_col >= 0 && !cells[mass_col].empty()) e.mass = Positive(cells[mass_col], "mass", path, line);
    if (density_col >= 0 && !cells[density_col].empty())
      e.density = Positive(cells[density_col], "density", path, line);
    if (poses_col >= 0 && !cells[poses_col].empty()) e.poses = (folder / cells[poses_col]).string();
    if (e.mass == 0.0 && e.density == 0.0) e.density = default_density;
    if (e.mass == 0.0 && !(e.density > 0.0))
      throw InputError(path, "object '" + e.name + "' has neither a mass nor a density (give --density)", line);
    m.entries.push_back(e);
  }
  if (columns.empty()) throw InputError(path, "manifest is empty (no header line name,mesh,mass)");
  if (m.entries.empty()) throw InputError(path, "manifest lists no objects");
  CheckUnique(m);
  return m;
}

Manifest LoadObjectsDir(const std::string& dir, double default_density) {
  std::error_code ec;
  if (!fs::is_directory(dir, ec)) throw InputError(dir, "objects folder not found (or not a folder)");
  const fs::path manifest = fs::path(dir) / "manifest.csv";
  if (fs::exists(manifest, ec)) return LoadManifest(manifest.string(), default_density);
  if (!(default_density > 0.0))
    throw InputError(dir, "objects folder has no manifest.csv: give --density (kg/m^3) for its meshes");
  Manifest m;
  m.path = dir;
  m.name = CorpusName(dir);
  std::vector<fs::path> meshes;
  for (const fs::directory_entry& f : fs::directory_iterator(dir)) {
    std::string ext = f.path().extension().string();
    std::transform(ext.begin(), ext.end(), ext.begin(), [](unsigned char c) { return std::tolower(c); });
    if (f.is_regular_file() && (ext == ".obj" || ext == ".stl" || ext == ".ply" || ext == ".off"))
      meshes.push_back(f.path());
  }
  std::sort(meshes.begin(), meshes.end());
  for (const fs::path& p : meshes) {
    ManifestEntry e;
    e.name = p.stem().string();
    if (!ValidName(e.name))
      throw InputError(p.string(), "mesh file name is not a valid object name (letters, digits, _ - .)");
    e.mesh = p.string();
    e.density = default_density;
    m.entries.push_back(e);
  }
  if (m.entries.empty()) throw InputError(dir, "objects folder holds no manifest.csv and no mesh files");
  CheckUnique(m);
  return m;
}

std::string ManifestText(const std::vector<ManifestEntry>& entries, const std::string& comment) {
  std::ostringstream s;
  std::istringstream lines(comment);
  for (std::string l; std::getline(lines, l);) s << "# " << l << "\n";
  s << "name,mesh,mass\n";
  for (const ManifestEntry& e : entries) {
    char mass[32];
    std::snprintf(mass, sizeof(mass), "%.4f", e.mass);
    s << e.name << "," << e.mesh << "," << mass << "\n";
  }
  return s.str();
}

}  // namespace graspsim
