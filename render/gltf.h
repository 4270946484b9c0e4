// glTF 2.0 files of RenderScene items, for viewers that turn a grasp around (three.js, Blender):
// a tree of named nodes a viewer can show or hide, each holding the triangles and lines of its
// items. Written with tinygltf; no tinygltf type here.
#pragma once

#include <string>
#include <vector>

#include "core/types.h"
#include "render/render_scene.h"

namespace graspsim {

// One node of the file. Its items are given in scene coordinates, as for a picture; the file
// holds them in the node's own frame (`frame`, the node in the scene frame), so a viewer or an
// animation can move the node as a whole (a link, the palm frame).
struct GltfNode {
  std::string name;                // unique in the document: "object", "hand/palm", "contacts"...
  int parent{-1};                  // index of the parent node in GltfDocument::nodes; -1: the root
  Pose frame{Pose::Identity()};    // the node in the scene frame (not relative to its parent)
  RenderScene items;               // meshes, spheres, arrows, cones, segments, wire boxes; no labels
};

// A node's motion for the document's animation: its frame in the scene frame (as GltfNode::frame)
// at each time, interpolated linearly between them (the rotation by slerp). A track's node must
// have a parent that does not move.
struct GltfTrack {
  int node{-1};                // index into GltfDocument::nodes
  std::vector<double> times;   // s, increasing
  std::vector<Pose> frames;    // one per time
};

struct GltfDocument {
  std::string root_name{"graspsim"};  // the root node: turns the scene's z-up into glTF's y-up
  std::vector<GltfNode> nodes;        // parents before their children
  std::string animation_name{"animation"};
  std::vector<GltfTrack> tracks;      // none: no animation
};

// The file's bytes: binary glTF (.glb) when `binary`, else glTF JSON with the buffer embedded as a
// data URI. Triangles are grouped by colour into primitives with one material per colour
// (translucent colours blended, double-sided), lines into LINES primitives with an unlit material
// (KHR_materials_unlit); identical vertices are shared through an index buffer. Positions in metres.
// Throws std::invalid_argument for a parent index that is not an earlier node, a repeated name, or
// a track without times, with a frame count unlike its time count or on no node.
std::string GltfBytes(const GltfDocument& document, bool binary);

// True for a path ending .glb or .gltf (any case); `binary` tells which.
bool IsGltfPath(const std::string& path, bool* binary = nullptr);

// Writes GltfBytes to `path` (.glb binary, .gltf JSON; whole or not at all, WriteFileAtomic).
// Throws std::invalid_argument for another extension.
void WriteGltf(const GltfDocument& document, const std::string& path);

}  // namespace graspsim
