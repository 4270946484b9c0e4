#include "experiment/sweep_state.h"

#include <nlohmann/json.hpp>

#include <cstdio>
#include <fstream>

#include "core/atomic_file.h"

namespace graspsim {
namespace {

using nlohmann::json;


json CellJson(const SweepCell& c) {
  return {{"object", c.object}, {"torque_ratio", c.torque_ratio}, {"stiffness_ratio", c.stiffness_ratio},
          {"stable", c.stable}, {"candidates", c.candidates}, {"seconds", c.seconds}};
}

SweepCell CellFromJson(const json& j) {
  return {j.at("object"), j.at("torque_ratio"), j.at("stiffness_ratio"), j.at("stable"), j.at("candidates"),
          j.at("seconds")};
}

}  // namespace

std::string CellKey(const std::string& object, double tr, double sr) {
  return object + "@" + FormatRatio(tr) + "/" + FormatRatio(sr);
}

std::string CellJsonText(const SweepCell& cell) { return CellJson(cell).dump(); }

SweepState::SweepState(const std::vector<const Scene*>& scenes, const SweepOptions& o)
    : path_(o.out_dir + "/sweep_state.json"), fresh_(o.fresh) {
  json objects = json::array();
  for (const Scene* s : scenes) objects.push_back({{"name", s->name}, {"path", s->path}});
  signature_ = json{{"objects", objects}, {"torque", o.torque.ToString()}, {"stiffness", o.stiffness.ToString()},
                    {"candidates", o.candidates}}.dump();
}

void SweepState::Load() {
  cells_.clear();
  std::ifstream in(path_);
  if (!in || fresh_) return;
  try {
    const json state = json::parse(in);
    if (state.at("signature") != json::parse(signature_)) return;
    for (const json& c : state.at("cells")) {
      const SweepCell cell = CellFromJson(c);
      cells_[CellKey(cell.object, cell.torque_ratio, cell.stiffness_ratio)] = cell;
    }
  } catch (const std::exception&) {
    cells_.clear();  // an unreadable state starts over
  }
}

void SweepState::Save() const {
  json cells = json::array();
  for (const auto& [key, cell] : cells_) cells.push_back(CellJson(cell));
  WriteFileAtomic(path_, json{{"signature", json::parse(signature_)}, {"cells", cells}}.dump(1) + "\n");
}

}  // namespace graspsim
