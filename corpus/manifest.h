// A corpus manifest (docs/design.md section 18): the objects of a corpus, one a line, as
//
//   # comments and blank lines are skipped
//   name,mesh,mass
//   random_0000,random_0000.obj,0.147
//
// The header names the columns: `name` and `mesh` (a path relative to the manifest's folder)
// are required, `mass` (kg), `density` (kg/m^3) and `poses` (a pose list of core/given_poses.h,
// relative to the manifest's folder: that object's given poses instead of its bounding box's
// candidates) optional; each row needs a mass or a density,
// from its own columns or the default density (--density). Names are unique, non-empty, of
// letters, digits, '_', '-' and '.'. Bad input throws InputError naming the file and the line.
#pragma once

#include <string>
#include <vector>

namespace graspsim {

struct ManifestEntry {
  std::string name;
  std::string mesh;      // as resolved: the manifest's folder joined with the row's path
  double mass{0.0};      // kg; 0 when the mass comes from the density
  double density{0.0};   // kg/m^3; used when mass is 0
  std::string poses;     // a pose list, resolved as `mesh` ("" : the bounding box's candidates)
  int line{0};           // in the manifest (0: an object found by listing a folder)
};

struct Manifest {
  std::string path;      // the manifest file, or the folder listed
  std::string name;      // the corpus name: the folder's name
  std::vector<ManifestEntry> entries;
};

// Reads a manifest; rows without mass or density get `default_density` (0: none, an error).
Manifest LoadManifest(const std::string& path, double default_density = 0.0);

// The objects of a folder: its manifest.csv when there is one, else every mesh file in it
// (.obj, .stl, .ply, .off; sorted by name, named by their stem) with `default_density`
// (required then: a folder without a manifest and no density is bad input).
Manifest LoadObjectsDir(const std::string& dir, double default_density = 0.0);

// The text of a manifest of the given rows (mesh paths as given), with `comment` lines on top.
std::string ManifestText(const std::vector<ManifestEntry>& entries, const std::string& comment);

}  // namespace graspsim
