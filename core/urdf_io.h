// Reading a URDF (urdfdom): kinematics, geometry and inertias of a hand, no actuation.
// Fixed joints are merged into their parent link (geometry and inertia).
#pragma once

#include <string>
#include <vector>

#include "core/hand.h"

namespace graspsim {

// Kinematics, geometry and inertias only (no actuation): from a URDF file or string.
// Throws InputError naming the file (and the URDF element).
// Every file read is appended to `files_read` when not null.
Hand LoadUrdf(const std::string& urdf_path, const std::string& palm_link,
              std::vector<std::string>* files_read = nullptr);
Hand ParseUrdf(const std::string& urdf_xml, const std::string& source, const std::string& palm_link,
               const std::string& mesh_base_dir, std::vector<std::string>* files_read = nullptr);

}  // namespace graspsim
