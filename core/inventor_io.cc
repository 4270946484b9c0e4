// Coin3D adapter: Inventor/VRML scene graphs -> Mesh. The only file that sees a Coin3D type.
#include "core/inventor_io.h"

#include <Inventor/SbMatrix.h>
#include <Inventor/SbVec3f.h>
#include <Inventor/SoDB.h>
#include <Inventor/SoInput.h>
#include <Inventor/SoPrimitiveVertex.h>
#include <Inventor/actions/SoCallbackAction.h>
#include <Inventor/errors/SoDebugError.h>
#include <Inventor/errors/SoError.h>
#include <Inventor/errors/SoReadError.h>
#include <Inventor/VRMLnodes/SoVRMLGroup.h>
#include <Inventor/nodes/SoSeparator.h>
#include <Inventor/nodes/SoShape.h>

#include <algorithm>
#include <array>
#include <cctype>
#include <filesystem>
#include <map>
#include <mutex>
#include <system_error>

#include "core/error.h"

namespace graspsim {
namespace {

namespace fs = std::filesystem;

// Coin3D keeps process-wide state (the database, the error handlers): one reader at a time.
std::mutex& CoinMutex() {
  static std::mutex m;
  return m;
}

// Collects Coin3D's error messages (instead of its default printing to stderr) while installed.
class CaptureCoinErrors {
 public:
  CaptureCoinErrors()
      : base_cb_(SoError::getHandlerCallback()),
        base_data_(SoError::getHandlerData()),
        read_cb_(SoReadError::getHandlerCallback()),
        read_data_(SoReadError::getHandlerData()),
        debug_cb_(SoDebugError::getHandlerCallback()),
        debug_data_(SoDebugError::getHandlerData()) {
    SoError::setHandlerCallback(&Collect, this);
    SoReadError::setHandlerCallback(&Collect, this);
    SoDebugError::setHandlerCallback(&Collect, this);
  }
  ~CaptureCoinErrors() {
    SoError::setHandlerCallback(base_cb_, base_data_);
    SoReadError::setHandlerCallback(read_cb_, read_data_);
    SoDebugError::setHandlerCallback(debug_cb_, debug_data_);
  }
  CaptureCoinErrors(const CaptureCoinErrors&) = delete;
  CaptureCoinErrors& operator=(const CaptureCoinErrors&) = delete;
  const std::string& text() const { return text_; }

 private:
  static void Collect(const SoError* error, void* data) {
    auto* self = static_cast<CaptureCoinErrors*>(data);
    std::string message = error->getDebugString().getString();
    std::replace(message.begin(), message.end(), '\n', ' ');
    while (!message.empty() && message.back() == ' ') message.pop_back();
    if (self->text_.size() < 2000) self->text_ += (self->text_.empty() ? "" : "; ") + message;
  }
  SoErrorCB* base_cb_;
  void* base_data_;
  SoErrorCB* read_cb_;
  void* read_data_;
  SoErrorCB* debug_cb_;
  void* debug_data_;
  std::string text_;
};

// The triangles of each shape node met by the callback action, in the file's root frame.
struct Collector {
  Mesh mesh;
  const SoShape* current{nullptr};
  std::map<std::array<double, 3>, int> index_of;  // merges a part's coincident vertices
  int Vertex(const SbMatrix& model, const SoPrimitiveVertex* v) {
    SbVec3f world;
    model.multVecMatrix(v->getPoint(), world);
    const Vec3 p(world[0], world[1], world[2]);
    MeshPart& part = mesh.parts.back();
    const auto [it, inserted] =
        index_of.emplace(std::array<double, 3>{p.x(), p.y(), p.z()}, static_cast<int>(part.vertices.size()));
    if (inserted) part.vertices.push_back(p);
    return it->second;
  }
};

SoCallbackAction::Response PreShape(void* data, SoCallbackAction*, const SoNode* node) {
  auto* c = static_cast<Collector*>(data);
  c->current = static_cast<const SoShape*>(node);
  MeshPart part;
  const std::string name = node->getName().getString();
  part.name = name.empty() ? "shape" + std::to_string(c->mesh.parts.size()) : name;
  c->mesh.parts.push_back(std::move(part));
  c->index_of.clear();
  return SoCallbackAction::CONTINUE;
}

void Triangle(void* data, SoCallbackAction* action, const SoPrimitiveVertex* v1, const SoPrimitiveVertex* v2,
              const SoPrimitiveVertex* v3) {
  auto* c = static_cast<Collector*>(data);
  if (c->mesh.parts.empty()) return;
  const SbMatrix& model = action->getModelMatrix();
  Eigen::Vector3i t(c->Vertex(model, v1), c->Vertex(model, v2), c->Vertex(model, v3));
  if (t[0] == t[1] || t[1] == t[2] || t[2] == t[0]) return;
  if (model.det3() < 0.0f) std::swap(t[1], t[2]);
  c->mesh.parts.back().triangles.push_back(t);
}

}  // namespace

bool IsInventorFile(const std::string& path) {
  std::string ext = fs::path(path).extension().string();
  std::transform(ext.begin(), ext.end(), ext.begin(), [](unsigned char ch) { return std::tolower(ch); });
  return ext == ".iv" || ext == ".wrl" || ext == ".vrml";
}

Mesh LoadInventorMesh(const std::string& path, double scale) {
  std::error_code ec;
  if (!fs::is_regular_file(path, ec))
    throw InputError(path, "cannot open Inventor/VRML file (missing, unreadable or not a regular file)");
  std::lock_guard<std::mutex> lock(CoinMutex());
  static std::once_flag init;
  std::call_once(init, [] { SoDB::init(); });
  CaptureCoinErrors errors;
  SoInput input;
  if (!input.openFile(path.c_str(), TRUE))
    throw InputError(path, "cannot open Inventor/VRML file" + (errors.text().empty() ? "" : ": " + errors.text()));
  if (!input.isValidFile()) {
    input.closeFile();
    throw InputError(path, "not an Open Inventor or VRML file (Coin3D finds no valid header)");
  }
  SoGroup* root = input.isFileVRML2() ? static_cast<SoGroup*>(SoDB::readAllVRML(&input))
                                      : static_cast<SoGroup*>(SoDB::readAll(&input));
  input.closeFile();
  if (root == nullptr)
    throw InputError(path, "Coin3D cannot read this Inventor/VRML file" +
                               (errors.text().empty() ? std::string() : ": " + errors.text()));
  root->ref();
  Collector collector;
  {
    SoCallbackAction action;
    action.addPreCallback(SoShape::getClassTypeId(), &PreShape, &collector);
    action.addTriangleCallback(SoShape::getClassTypeId(), &Triangle, &collector);
    action.apply(root);
  }
  root->unref();
  Mesh out;
  for (MeshPart& part : collector.mesh.parts) {
    if (part.triangles.empty()) continue;
    for (Vec3& v : part.vertices) v *= scale;
    out.parts.push_back(std::move(part));
  }
  if (out.Empty()) throw InputError(path, "the Inventor/VRML file holds no triangles");
  return out;
}

}  // namespace graspsim
