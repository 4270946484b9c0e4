// GraspIt! model files (docs/design.md section 19): a body XML (an object or a robot link) and a
// robot XML (palm, chains of Denavit-Hartenberg joints, DOFs) read into graspsim's types, SI
// units. GraspIt!'s units are millimetres and grams; its inertia matrix is per unit mass (mm^2).
#pragma once

#include <optional>
#include <string>
#include <vector>

#include "core/hand.h"
#include "core/mesh.h"
#include "core/types.h"
#include "core/warnings.h"

namespace graspsim {

// GraspIt!'s length unit in metres and its mass unit in kilograms.
constexpr double kGraspitMetre = 1e-3;
constexpr double kGraspitKilogram = 1e-3;
// GraspIt!'s compliant DOF turns its force into joint torques through a moment arm of 40 mm
// times each joint's coupling ratio (the factor of dN in the joint's theta expression).
constexpr double kGraspitMomentArm = 0.040;

// A `graspit:` path of a YAML file: a leading $GRASPIT or ${GRASPIT} becomes the GRASPIT
// environment variable (the GraspIt! installation's folder, as GraspIt! itself uses it). Throws
// InputError naming `source` when the path needs it and it is unset or empty.
std::string ExpandGraspitVariable(const std::string& path, const std::string& source);

// A body XML as written, in the file's units; each element's line (1-based, -1 when absent).
struct GraspitBody {
  std::string xml_path;
  std::string geometry_path;        // <geometryFile>, absolute
  int geometry_line{-1};
  double geometry_scaling{1.0};     // <geometryScaling>
  int scaling_line{-1};
  Pose geometry_offset{Pose::Identity()};  // <geometryOffset><transform>, GraspIt! units (applied after the scaling)
  std::optional<double> mass;       // <mass>, grams
  int mass_line{-1};
  std::optional<Vec3> cog;          // <cog>, mm, body frame
  int cog_line{-1};
  std::optional<Mat3> inertia;      // <inertia_matrix>, per unit mass (mm^2) about the cog, symmetrised
  int inertia_line{-1};
};

// Reads a body XML. Throws InputError naming the file and the element's line (a missing file, a
// missing <geometryFile>, a value that is not a number, a mass or scaling that is not positive,
// a <cog> that is not 3 numbers, an <inertia_matrix> that is not 9). Warnings (an asymmetric
// inertia matrix, elements graspsim does not use) go to `warn`, each "<file>: ...".
GraspitBody ReadGraspitBody(const std::string& xml_path, const WarningSink& warn = {});

// The body's geometry in its body frame times `metres_per_unit` (GraspIt!'s offset and the given
// `geometry_scaling` applied): .iv/.wrl through Coin3D, any other file through assimp (LoadMesh).
Mesh LoadGraspitGeometry(const GraspitBody& body, double geometry_scaling, double metres_per_unit = kGraspitMetre);

// Reads a robot XML into a Hand in graspsim's hand frame: GraspIt!'s approach frame (its
// <approachDirection>: origin at the reference location, +z the direction). Joint j of chain i
// is "chain<i>_joint<j>" and moves link "chain<i>_link<j>"; the palm is "palm". The actuation
// is filled from the file: moment arm kGraspitMomentArm x the coupling ratio, stiffness from
// <springStiffness> (N mm/rad; 0 when absent), rest angle <restValue>; the hand YAML completes or
// overrides it. Every file read is appended to `files_read`. Throws InputError naming the file
// and the element (and line) for anything it cannot read.
Hand LoadGraspitRobot(const std::string& xml_path, std::vector<std::string>* files_read = nullptr,
                      const WarningSink& warn = {});

}  // namespace graspsim
