// The Python module `graspsim` (docs/design.md section 16): pybind11 bindings over the library's
// own API (python/scene_handle.h holds a scene's shared state). Every pybind11 type stays in
// this file. Poses are 4 x 4 homogeneous numpy arrays (child frame in the parent frame), vectors
// and joint angles 1-D float64 arrays, in SI units; outcomes and verdicts are the strings of
// results.json. The long calls release the GIL and take a thread count.
#include <pybind11/eigen.h>
#include <pybind11/numpy.h>
#include <pybind11/pybind11.h>
#include <pybind11/stl.h>

#include <algorithm>
#include <atomic>
#include <chrono>
#include <filesystem>
#include <optional>
#include <sstream>
#include <string>
#include <utility>
#include <vector>

#include "core/error.h"
#include "core/given_poses.h"
#include "core/scene_params.h"
#include "python/scene_handle.h"
#include "render/camera.h"
#include "render/gltf.h"
#include "report/grasp_gltf.h"
#include "experiment/design_sweep.h"
#include "report/sweep_outputs.h"

namespace py = pybind11;

namespace graspsim {
namespace {

using Matrix4 = Eigen::Matrix4d;
using Design = std::optional<std::pair<double, double>>;
using SceneRef = std::shared_ptr<SceneHandle>;

Matrix4 PoseMatrix(const Pose& pose) { return pose.matrix(); }

// The final contacts of an analysis, as arrays.
struct Contacts {
  std::vector<QsContact> items;
};

// Points or normals as an (n, 3) float64 array.
py::array_t<double> ContactPoints(const Contacts& c, bool normals) {
  py::array_t<double> out(std::vector<py::ssize_t>{static_cast<py::ssize_t>(c.items.size()), 3});
  auto a = out.mutable_unchecked<2>();
  for (size_t i = 0; i < c.items.size(); ++i) {
    const Vec3& v = normals ? c.items[i].normal : c.items[i].point;
    for (int k = 0; k < 3; ++k) a(i, k) = v[k];
  }
  return out;
}

// A result of the design sweep: the cells and their counts as an (objects x torque x
// stiffness) array, with the library's best cell.
struct SweepResult {
  std::vector<SweepCell> cells;
  std::vector<std::string> objects;
  std::vector<double> torque;
  std::vector<double> stiffness;
  std::vector<int> candidates;  // per object
  SweepSummary best;
  double seconds{0.0};
};

// A Candidate or QsResult remembers the scene it was made from (docs/design.md section 16): the
// scene's identity, name and file in attribute kSceneTag, and for an analysis its candidate's id.
constexpr const char* kSceneTag = "_graspsim_scene";

py::object Tagged(py::object o, const SceneHandle& scene, int candidate = -1) {
  o.attr(kSceneTag) = py::make_tuple(scene.identity(), scene.scene().name, scene.scene().path, candidate);
  return o;
}

template <typename T>
py::list TaggedList(const std::vector<T>& items, const SceneHandle& scene, const std::vector<Candidate>* of = nullptr) {
  py::list out;
  for (size_t i = 0; i < items.size(); ++i) out.append(Tagged(py::cast(items[i]), scene, of ? (*of)[i].id : -1));
  return out;
}

// ValueError naming both scenes when `o` (`what`: "candidate", "analysis") was made from a scene
// other than `scene`; an object without a tag is taken as it is.
void CheckSceneTag(const py::handle& o, const SceneHandle& scene, const char* what) {
  if (!py::hasattr(o, kSceneTag)) return;
  const py::tuple tag = o.attr(kSceneTag);
  if (tag[0].cast<std::uint64_t>() == scene.identity()) return;
  const std::string name = tag[1].cast<std::string>(), path = tag[2].cast<std::string>();
  const std::string here = "scene '" + scene.scene().name + "' (" + scene.scene().path + ")";
  const bool same_file = name == scene.scene().name && path == scene.scene().path;
  throw py::value_error(std::string("the ") + what + " is from " +
                        (same_file ? "another version of " + here + ", loaded before it changed"
                                   : "scene '" + name + "' (" + path + ")") +
                        ", not from " + here + ": give it with the scene it came from");
}

// A candidate given as a Candidate or as its id in the scene's list.
Candidate ResolveCandidate(const SceneHandle& scene, const py::handle& candidate) {
  if (py::isinstance<Candidate>(candidate)) {
    CheckSceneTag(candidate, scene, "candidate");
    return candidate.cast<Candidate>();
  }
  if (py::isinstance<py::bool_>(candidate))
    throw py::type_error("a candidate is a graspsim.Candidate or an int id, not a bool");
  if (py::isinstance<py::int_>(candidate)) return scene.CandidateById(candidate.cast<int>());
  throw py::type_error("a candidate is a graspsim.Candidate or an int id, not " +
                       std::string(py::str(py::type::of(candidate).attr("__name__"))));
}

// None: every candidate of the scene; otherwise each item resolved as above.
std::vector<Candidate> ResolveCandidates(const SceneHandle& scene, const py::object& candidates) {
  if (candidates.is_none()) return scene.candidates();
  std::vector<Candidate> out;
  for (const py::handle item : candidates) out.push_back(ResolveCandidate(scene, item));
  return out;
}

Actuation DesignActuation(const SceneHandle& scene, const Design& design) {
  if (design && !(design->first > 0.0 && design->second > 0.0))
    throw py::value_error("design ratios (torque_ratio, stiffness_ratio) must be positive");
  return scene.ActuationFor(design ? &*design : nullptr);
}

void CheckThreads(int threads) {
  if (threads < 0) throw py::value_error("threads must be >= 0 (0: all cores)");
}

// Load warnings go to Python's warnings module (category graspsim.SceneWarning).
void Warn(const std::vector<std::string>& warnings, PyObject* category) {
  for (const std::string& w : warnings)
    if (PyErr_WarnEx(category, w.c_str(), 1) != 0) throw py::error_already_set();  // warnings as errors
}

py::object ParamToPython(const ParamValue& value) {
  return std::visit([](const auto& v) -> py::object { return py::cast(v); }, value);
}

// An RGBA image as an H x W x 3 uint8 array (the pictures are opaque).
py::array_t<uint8_t> ToRgbArray(const Image& img) {
  py::array_t<uint8_t> out(std::vector<py::ssize_t>{img.height, img.width, 3});
  auto a = out.mutable_unchecked<3>();
  for (int y = 0; y < img.height; ++y)
    for (int x = 0; x < img.width; ++x) {
      const uint8_t* p = img.Pixel(x, y);
      for (int k = 0; k < 3; ++k) a(y, x, k) = p[k];
    }
  return out;
}

// A (start, stop, step) range, checked as the sweep tool checks its --torque and --stiffness.
RatioRange ToRange(const std::tuple<double, double, double>& t, const char* what) {
  std::ostringstream text;
  text.precision(17);
  text << std::get<0>(t) << ":" << std::get<1>(t) << ":" << std::get<2>(t);
  try {
    return ParseRatioRange(text.str());
  } catch (const std::invalid_argument& e) {
    throw py::value_error(std::string(what) + ": " + e.what());
  }
}

std::string TemporaryFolder() {
  static std::atomic<int> counter{0};
  const auto stamp = std::chrono::steady_clock::now().time_since_epoch().count();
  const std::filesystem::path dir = std::filesystem::temp_directory_path() /
                                    ("graspsim_sweep_" + std::to_string(stamp) + "_" + std::to_string(counter++));
  std::filesystem::create_directories(dir);
  return dir.string();
}

SweepResult Sweep(const std::vector<SceneRef>& scenes, const std::tuple<double, double, double>& torque,
                  const std::tuple<double, double, double>& stiffness, int candidates, int threads,
                  const std::optional<std::string>& out_dir, bool fresh, bool progress) {
  if (scenes.empty()) throw py::value_error("sweep needs at least one scene");
  if (candidates < 1) throw py::value_error("candidates must be >= 1");
  CheckThreads(threads);
  SweepOptions options;
  options.torque = ToRange(torque, "torque");
  options.stiffness = ToRange(stiffness, "stiffness");
  options.candidates = candidates;
  options.threads = threads;
  options.fresh = fresh;
  options.quiet = !progress;
  options.out_dir = out_dir ? *out_dir : TemporaryFolder();
  SweepResult result;
  {
    py::gil_scoped_release release;
    const auto t0 = std::chrono::steady_clock::now();
    try {
      result.cells = RunSweep(scenes, options);
      result.seconds = std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
      result.best = WriteSweepOutputs(result.cells, options, result.seconds);
    } catch (...) {
      if (!out_dir) std::filesystem::remove_all(options.out_dir);
      throw;
    }
    if (!out_dir) std::filesystem::remove_all(options.out_dir);
  }
  for (const SceneRef& s : scenes) result.objects.push_back(s->scene().name);
  result.torque = options.torque.Values();
  result.stiffness = options.stiffness.Values();
  const size_t per_object = result.torque.size() * result.stiffness.size();
  for (size_t o = 0; o < result.objects.size(); ++o) result.candidates.push_back(result.cells[o * per_object].candidates);
  return result;
}

py::array_t<int> SweepCounts(const SweepResult& r) {
  const size_t nt = r.torque.size(), ns = r.stiffness.size();
  py::array_t<int> out(std::vector<py::ssize_t>{static_cast<py::ssize_t>(r.objects.size()),
                                                static_cast<py::ssize_t>(nt), static_cast<py::ssize_t>(ns)});
  auto a = out.mutable_unchecked<3>();
  for (size_t o = 0; o < r.objects.size(); ++o)
    for (size_t t = 0; t < nt; ++t)
      for (size_t s = 0; s < ns; ++s) a(o, t, s) = r.cells[(o * nt + t) * ns + s].stable;
  return out;
}

std::string CandidateRepr(const Candidate& c) {
  if (c.given)
    return "<graspsim.Candidate " + std::to_string(c.id) + ": a given pose" + (c.advance ? ", advanced>" : ">");
  return "<graspsim.Candidate " + std::to_string(c.id) + ": face " + c.face + ", roll " +
         std::to_string(static_cast<int>(c.roll_deg)) + " deg>";
}

// A 4 x 4 array as a rigid pose (core/given_poses.h checks it), `what` naming it in errors.
Pose PoseFromArray(const Matrix4& m, const std::string& what) {
  std::vector<std::vector<double>> rows(4, std::vector<double>(4));
  for (int i = 0; i < 4; ++i)
    for (int k = 0; k < 4; ++k) rows[i][k] = m(i, k);
  return PoseFromMatrix(rows, PoseSource{what, -1});
}

Candidate CandidateFromPose(const SceneHandle& s, const Matrix4& pose, int id, const std::optional<VecX>& joints,
                            const std::optional<Vec3>& approach, bool advance, const std::string& frame) {
  if (id < 0) throw py::value_error("id must be >= 0");
  if (frame != "palm" && frame != "graspit") throw py::value_error("frame must be 'palm' or 'graspit', not '" + frame + "'");
  const Scene& scene = s.scene();
  Pose palm = PoseFromArray(pose, "pose");
  if (frame == "graspit") {
    if (!scene.hand.graspit)
      throw py::value_error("frame 'graspit' needs a GraspIt! robot; the hand '" + scene.hand.name + "' is not one");
    palm = PalmFromBaseInMillimetres(scene.hand, palm);
  }
  const PoseSource source{"pose", -1};
  Candidate c = GivenCandidate(scene, id, palm, joints.value_or(VecX()), approach.value_or(Vec3::Zero()), advance, source);
  const std::string far = FarPoseWarning(scene, c, source);
  if (!far.empty()) Warn({far}, PyExc_UserWarning);
  return c;
}

}  // namespace
}  // namespace graspsim

using namespace graspsim;

PYBIND11_MODULE(graspsim, m) {
  m.doc() =
      "graspsim: quasistatic grasp analysis of underactuated compliant hands (Ipopt), checked "
      "against a dynamic simulation (Bullet, MuJoCo or both), with off-screen pictures and the design sweep.\n\n"
      "    scene = graspsim.load_scene('scenes/mug.yaml')\n"
      "    r = graspsim.analyze(scene, scene.candidates()[12])\n"
      "    r.outcome, r.quality, r.epsilon, r.contacts.points\n\n"
      "Units are SI; poses are 4 x 4 homogeneous arrays (a child frame in its parent frame, the "
      "palm in the object frame); joint angles are radians in the hand's joint order. Long calls "
      "release the GIL; those over many candidates take `threads` (0: all cores).";
  m.attr("__version__") = GRASPSIM_VERSION;

  // InputError: bad input (file missing, syntax, unknown key, bad value), with the C++
  // message "FILE[:LINE]: message" and attributes `file` and `line`.
  static py::exception<InputError> input_error(m, "InputError", PyExc_ValueError);
  input_error.doc() =
      "Bad input (a missing or malformed scene, hand, URDF or mesh file, or a bad value): the "
      "message is 'FILE[:LINE]: message', as the command-line tools print it. Subclass of "
      "ValueError; `file` is the file named and `line` the 1-based line (-1 when not known).";
  py::register_exception_translator([](std::exception_ptr p) {
    try {
      if (p) std::rethrow_exception(p);
    } catch (const InputError& e) {
      py::object error = py::handle(input_error.ptr())(e.what());  // an instance of the type
      error.attr("file") = e.file();
      error.attr("line") = e.line();
      PyErr_SetObject(input_error.ptr(), error.ptr());
    }
  });
  // Held for the life of the process, as the module's other types are.
  static PyObject* scene_warning = PyErr_NewExceptionWithDoc(
      "graspsim.SceneWarning", "A warning given while loading a scene (e.g. an object mesh repaired on import).",
      PyExc_UserWarning, nullptr);
  if (!scene_warning) throw py::error_already_set();
  m.attr("SceneWarning") = py::handle(scene_warning);

  py::class_<Candidate>(m, "Candidate",
                        "A grasp candidate on the object's bounding box (docs/design.md section 6): the "
                        "hand outside the box, its +z along the approach. It belongs to the scene it "
                        "came from: another scene refuses it.",
                        py::dynamic_attr())
      .def_readonly("id", &Candidate::id, "Index in the scene's candidate list.")
      .def_readonly("face", &Candidate::face, "The box face approached: '+x', '-x', ...")
      .def_readonly("roll_deg", &Candidate::roll_deg, "Hand roll about the approach (degrees).")
      .def_property_readonly("approach", [](const Candidate& c) -> Vec3 { return c.approach; },
                             "Unit approach direction (object frame), shape (3,).")
      .def_property_readonly("face_point", [](const Candidate& c) -> Vec3 { return c.face_point; },
                             "The grid point on the box face (object frame, m), shape (3,).")
      .def_property_readonly("start", [](const Candidate& c) { return PoseMatrix(c.start); },
                             "Start pose of the palm in the object frame, 4 x 4 (a given pose: that pose).")
      .def_readonly("given", &Candidate::given, "True for a pose given by the user (Candidate.from_pose, read_poses).")
      .def_readonly("advance", &Candidate::advance,
                    "A given pose: advanced along `approach` to first contact (else analysed where it is).")
      .def_property_readonly("posture", [](const Candidate& c) -> VecX { return c.posture; },
                             "A given pose's start posture (rad, joint order; empty: the rest posture).")
      .def_static("from_pose",
                  [](const SceneRef& s, const Matrix4& pose, int id, const std::optional<VecX>& joints,
                     const std::optional<Vec3>& approach, bool advance, const std::string& frame) {
                    return Tagged(py::cast(CandidateFromPose(*s, pose, id, joints, approach, advance, frame)), *s);
                  },
                  py::arg("scene"), py::arg("pose"), py::arg("id") = 0,
                  py::arg("joints") = py::none(), py::arg("approach") = py::none(), py::arg("advance") = false,
                  py::arg("frame") = "palm",
                  "A candidate at a pose of your own (docs/design.md section 6, 'Given poses'): `pose` 4 x 4, the "
                  "palm frame in the object frame (m); frame='graspit': a GraspIt! robot's own frame, translation "
                  "in mm. `joints` a start posture (rad, one per joint, within the limits: the springs rest there), "
                  "`approach` the direction to advance along (object frame; default the palm's +z), `advance` "
                  "moves the hand along it to first contact, else it is analysed where it is (a pose inside the "
                  "object gives outcome 'penetrates'). Raises graspsim.InputError for a pose that is not rigid "
                  "or joints out of range; warns for a palm beyond the hand's reach of the object.")
      .def("__repr__", &CandidateRepr);

  py::class_<Placement>(m, "Placement",
                        "The hand advanced along its approach to first contact (docs/design.md section 12).")
      .def_readonly("contact", &Placement::contact, "False when no link touched the object within reach.")
      .def_readonly("penetrates", &Placement::penetrates,
                    "A given pose analysed where it is puts a link inside the object (then contact is False).")
      .def_property_readonly("palm", [](const Placement& p) { return PoseMatrix(p.palm_in_object); },
                             "Palm pose in the object frame at first contact, 4 x 4.")
      .def_property_readonly("q", [](const Placement& p) -> VecX { return p.q; },
                             "Joint angles the hand is placed in (its rest posture, rad).")
      .def_readonly("travel", &Placement::travel, "Distance advanced from the candidate's start (m).")
      .def_readonly("first_link", &Placement::first_link, "Index of the link that touched first (-1: none).");

  py::class_<Contacts>(m, "Contacts", "The final contacts of an analysis, in the object frame.")
      .def_property_readonly("points", [](const Contacts& c) { return ContactPoints(c, false); },
                             "Contact points on the object (m), shape (n, 3).")
      .def_property_readonly("normals", [](const Contacts& c) { return ContactPoints(c, true); },
                             "Unit normals from the hand into the object, shape (n, 3).")
      .def_property_readonly("links",
                             [](const Contacts& c) {
                               std::vector<int> v;
                               for (const QsContact& k : c.items) v.push_back(k.link);
                               return py::array_t<int>(v.size(), v.data());
                             },
                             "Hand link index of each contact, shape (n,).")
      .def_property_readonly("link_names",
                             [](const Contacts& c) {
                               std::vector<std::string> v;
                               for (const QsContact& k : c.items) v.push_back(k.link_name);
                               return v;
                             },
                             "Hand link name of each contact.")
      .def_property_readonly("mu",
                             [](const Contacts& c) {
                               VecX v(c.items.size());
                               for (size_t i = 0; i < c.items.size(); ++i) v[i] = c.items[i].mu;
                               return v;
                             },
                             "Friction coefficient of each contact, shape (n,).")
      .def("__len__", [](const Contacts& c) { return c.items.size(); }, "Number of contacts.");

  py::class_<QsEvent>(m, "QsEvent", "One contact-force QP solved during the closing (or the final one).")
      .def_property_readonly("stage", [](const QsEvent& e) { return std::string(StageName(e.stage)); },
                             "'closing' (a new contact) or 'final' (alpha = tendon_force).")
      .def_readonly("alpha", &QsEvent::alpha,
                    "Tendon (ramp) force at the event (N); with several tendons each pulls min(alpha, its max).")
      .def_readonly("new_links", &QsEvent::new_links, "Links that touched at this event.")
      .def_property_readonly("qp_status", [](const QsEvent& e) { return std::string(QpStatusName(e.qp_status)); },
                             "'optimal', 'infeasible' or 'error'.")
      .def_readonly("unbalanced_force", &QsEvent::unbalanced_force, "|o_f| (N).")
      .def_readonly("unbalanced_torque", &QsEvent::unbalanced_torque, "|o_t| (N m).")
      .def_readonly("unbalanced", &QsEvent::unbalanced, "|o| with torque over rho (N).")
      .def_readonly("num_contacts", &QsEvent::num_contacts, "Contacts in the QP.");

  py::class_<QsResult>(m, "QsResult",
                       "The quasistatic analysis of one candidate (Algorithm 1; docs/design.md section 5).",
                       py::dynamic_attr())
      .def_property_readonly("outcome", [](const QsResult& r) { return std::string(OutcomeName(r.outcome)); },
                             "'stable', 'slip', 'pushed', 'final_slip', 'no_contact', 'too_few_contacts', "
                             "'low_epsilon', 'solver_error' or 'drops_weight'.")
      .def_property_readonly("stable", &IsStable, "True when the outcome is 'stable' (the one definition).")
      .def_readonly("message", &QsResult::message, "Why the analysis ended as it did.")
      .def_readonly("weight_margin", &QsResult::weight_margin,
                    "Largest multiple of the weight held through the compliance (-1 when not computed).")
      .def_readonly("robustness", &QsResult::robustness,
                    "Share of the perturbed palm poses that stay stable, in [0, 1] (-1 when not computed: "
                    "not stable, or no pose samples).")
      .def_property_readonly(
          "quasidynamic",
          [](const QsResult& r) -> py::object {
            if (!r.qd.computed) return py::none();
            py::dict d;
            d["close_displacement"] = r.qd.close_displacement;
            d["displacement"] = r.qd.displacement;
            d["rotation_deg"] = r.qd.rotation_deg;
            d["hold_motion"] = r.qd.hold_motion;
            d["close_steps"] = r.qd.close_steps;
            d["hold_steps"] = r.qd.hold_steps;
            d["relaxed_steps"] = r.qd.relaxed_steps;
            d["touching_links"] = r.qd.touching_links;
            d["palm_touching"] = r.qd.palm_touching;
            d["object_in_start"] = PoseMatrix(r.qd.object_in_start);
            return d;
          },
          "quasistatic.model quasidynamic: the closing and hold figures as results.json's "
          "quasistatic.quasidynamic (a dict; None under the other models).")
      .def_property_readonly("palm", [](const QsResult& r) { return PoseMatrix(r.palm_in_object); },
                             "Palm pose in the object frame after the placement, 4 x 4.")
      .def_property_readonly("final_q", [](const QsResult& r) -> VecX { return r.final_q; },
                             "Joint angles at the end of the closing (rad).")
      .def_property_readonly("tendon_forces", [](const QsResult& r) -> VecX { return r.tendon_forces; },
                             "Each tendon's force where the analysis ended (N): its maximum after the final QP.")
      .def_property_readonly("contacts", [](const QsResult& r) { return Contacts{r.contacts}; },
                             "The final contacts (graspsim.Contacts: points, normals, links...).")
      .def_readonly("events", &QsResult::events, "Every QP solved, in order (graspsim.QsEvent).")
      .def_readonly("quality", &QsResult::quality,
                    "Final unbalanced wrench |o| (N; smaller is better); under the quasi-dynamic model the hold "
                    "motion as a share of the held limits.")
      .def_readonly("epsilon", &QsResult::epsilon, "GWS epsilon (Ferrari-Canny L1) of the final contacts.")
      .def_readonly("max_unbalanced", &QsResult::max_unbalanced, "Largest |o_f| over the closing QPs (N).")
      .def_readonly("final_unbalanced", &QsResult::final_unbalanced, "|o| of the final QP (N).")
      .def_readonly("final_unbalanced_force", &QsResult::final_unbalanced_force, "|o_f| of the final QP (N).")
      .def_readonly("final_unbalanced_torque", &QsResult::final_unbalanced_torque, "|o_t| of the final QP (N m).")
      .def_property_readonly("com", [](const QsResult& r) -> Vec3 { return r.com; }, "Object com (object frame, m).")
      .def_readonly("rho", &QsResult::rho, "Torque scale: largest com-vertex distance (m).")
      .def_readonly("num_qps", &QsResult::num_qps, "QPs solved.")
      .def_readonly("num_distance_queries", &QsResult::num_distance_queries, "Link-object distance queries.")
      .def_readonly("seconds", &QsResult::seconds, "Time of the placement, the analysis and the pose robustness in C++ (s).")
      .def_readonly("qp_seconds", &QsResult::qp_seconds, "Of which in the QP solver (s).")
      .def("__repr__", [](const QsResult& r) {
        return "<graspsim.QsResult " + std::string(OutcomeName(r.outcome)) + ", quality " +
               std::to_string(r.quality) + ", epsilon " + std::to_string(r.epsilon) + ">";
      });

  py::class_<DynamicResult>(m, "DynamicResult", "The dynamic check of one grasp on the scene's engine(s) (docs/design.md sections 7 and 7a).")
      .def_property_readonly("verdict", [](const DynamicResult& r) { return std::string(VerdictName(r.verdict)); },
                             "'held', 'dropped', 'ejected', 'sim_error' or 'no_contact'.")
      .def_property_readonly("held", [](const DynamicResult& r) { return r.verdict == DynamicResult::Verdict::kHeld; },
                             "True when the verdict is 'held'.")
      .def_readonly("message", &DynamicResult::message, "Why the run ended as it did.")
      .def_readonly("displacement", &DynamicResult::displacement, "Com motion relative to the palm over the hold (m).")
      .def_readonly("rotation_deg", &DynamicResult::rotation_deg, "Rotation relative to the palm over the hold (deg).")
      .def_readonly("slip_speed", &DynamicResult::slip_speed, "Com speed relative to the palm at the end (m/s).")
      .def_readonly("close_displacement", &DynamicResult::close_displacement,
                    "Largest com motion relative to the palm while closing (m).")
      .def_readonly("links_touching", &DynamicResult::links_touching, "Hand links touching at the end (palm included).")
      .def_readonly("touching_links", &DynamicResult::touching_links, "Their link indices, ascending.")
      .def_readonly("max_penetration", &DynamicResult::max_penetration, "Deepest hand-object contact (m).")
      .def_readonly("steps", &DynamicResult::steps, "Time steps taken.")
      .def_readonly("close_steps", &DynamicResult::close_steps, "Of the steps, those of the closing.")
      .def_readonly("hold_direction", &DynamicResult::hold_direction,
                    "hold_test directions: the hand axis whose hold failed (empty if none).")
      .def_readonly("wall_seconds", &DynamicResult::wall_seconds, "World construction and stepping (s).")
      .def_property_readonly("final_object_in_palm", [](const DynamicResult& r) { return PoseMatrix(r.final_object_in_palm); },
                             "Object frame in the palm frame at the end, 4 x 4.")
      .def_property_readonly("final_q", [](const DynamicResult& r) -> VecX { return r.final_q; },
                             "Joint angles at the end (rad).")
      .def("__repr__", [](const DynamicResult& r) {
        return "<graspsim.DynamicResult " + std::string(VerdictName(r.verdict)) + ", displacement " +
               std::to_string(r.displacement) + " m>";
      });

  py::class_<SceneHandle, SceneRef>(
      m, "Scene",
      "An immutable scene (hand, object, run parameters). Its geometry is built once, on first use, "
      "and shared by every call on every thread.")
      .def(py::init([](const std::string& hand, const std::string& mesh, double mass, const std::string& name,
                       double scale, const std::optional<std::string>& cache_dir, bool size_limit) {
             std::vector<std::string> warnings;
             SceneRef s;
             {
               py::gil_scoped_release release;
               s = SceneHandle::FromFiles(hand, mesh, mass, name, scale, cache_dir.value_or(""), &warnings, size_limit);
             }
             Warn(warnings, scene_warning);
             return s;
           }),
           py::arg("hand"), py::arg("mesh"), py::arg("mass"), py::arg("name") = "", py::arg("scale") = 1.0,
           py::arg("cache_dir") = py::none(), py::arg("size_limit") = true,
           "A scene of a hand YAML file and an object mesh (OBJ, STL, PLY...) of `mass` kg, mesh "
           "coordinates times `scale`, every run parameter at its default (docs/design.md section 4). "
           "`name` defaults to the mesh file's stem; `cache_dir` keeps a one-surface object's convex "
           "decomposition between runs. Raises graspsim.InputError naming the bad file, or the scene "
           "when it is beyond the candidate and memory bounds (size_limit=False runs it anyway).")
      .def_property_readonly("name", [](const SceneHandle& s) { return s.scene().name; }, "The scene's name.")
      .def_property_readonly("path", [](const SceneHandle& s) { return s.scene().path; }, "The scene file.")
      .def_property_readonly("files_read", [](const SceneHandle& s) { return s.scene().files_read; },
                             "Every file read while loading.")
      .def_property_readonly("warnings", [](const SceneHandle& s) { return s.scene().warnings; },
                             "Every warning given while loading, in order.")
      .def_property_readonly("joint_names",
                             [](const SceneHandle& s) {
                               std::vector<std::string> v;
                               for (const Joint& j : s.scene().hand.joints) v.push_back(j.name);
                               return v;
                             },
                             "The hand's joints, in the order of every joint-angle array.")
      .def_property_readonly("link_names",
                             [](const SceneHandle& s) {
                               std::vector<std::string> v;
                               for (const Link& l : s.scene().hand.links) v.push_back(l.name);
                               return v;
                             },
                             "The hand's links (index 0 the palm).")
      .def_property_readonly("rest_posture", [](const SceneHandle& s) -> VecX { return s.scene().hand.RestPosture(); },
                             "The hand's rest joint angles (rad).")
      .def_property_readonly("mass", [](const SceneHandle& s) { return s.scene().object.mass; }, "Object mass (kg).")
      .def_property_readonly("com", [](const SceneHandle& s) -> Vec3 { return s.scene().object.mass_properties.com; },
                             "Object com (object frame, m).")
      .def_property_readonly("rho", [](const SceneHandle& s) { return s.scene().object.rho; },
                             "Largest com-vertex distance (m).")
      .def_property_readonly("bbox",
                             [](const SceneHandle& s) {
                               Eigen::Matrix<double, 2, 3, Eigen::RowMajor> b;
                               b.row(0) = s.scene().object.bbox.min;
                               b.row(1) = s.scene().object.bbox.max;
                               return b;
                             },
                             "Object bounding box (object frame, m): rows min and max, shape (2, 3).")
      .def_property_readonly("object_pose", [](const SceneHandle& s) { return PoseMatrix(s.scene().object.pose); },
                             "Object frame in the world, 4 x 4.")
      .def_property_readonly("parameters",
                             [](const SceneHandle& s) {
                               py::dict out;
                               for (const ParamSection& section : SceneParamSections()) {
                                 py::dict d;
                                 for (const SceneParam& p : section.params) d[p.key.c_str()] = ParamToPython(p.get(s.scene().contact, s.options()));
                                 out[section.name.c_str()] = d;
                               }
                               return out;
                             },
                             "The run parameters, {section: {key: value}} as in the scene YAML.")
      .def("candidates", [](const SceneHandle& s) { return TaggedList(s.candidates(), s); },
           "The scene's grasp candidates, in their deterministic order (ids 0, 1, ...).")
      .def("candidate",
           [](const SceneHandle& s, const py::object& id) {
             if (py::isinstance<py::bool_>(id) || !py::isinstance<py::int_>(id))
               throw py::type_error("a candidate id is an int, not " +
                                    std::string(py::str(py::type::of(id).attr("__name__"))));
             return Tagged(py::cast(s.CandidateById(id.cast<int>())), s);
           },
           py::arg("id"), "The candidate with this id; graspsim.InputError when there is none.")
      .def("__repr__", [](const SceneHandle& s) {
        return "<graspsim.Scene '" + s.scene().name + "': " + std::to_string(s.candidates().size()) + " candidates>";
      });

  m.def(
      "load_scene",
      [](const std::string& path, const std::optional<std::string>& cache_dir, bool size_limit) {
        std::vector<std::string> warnings;
        SceneRef s;
        {
          py::gil_scoped_release release;
          s = SceneHandle::Load(path, cache_dir.value_or(""), &warnings, size_limit);
        }
        Warn(warnings, scene_warning);
        return s;
      },
      py::arg("path"), py::arg("cache_dir") = py::none(), py::arg("size_limit") = true,
      "Loads a scene YAML and everything it names (paths relative to the file). Bad input raises "
      "graspsim.InputError with the message the tools print ('FILE[:LINE]: message'), as does a "
      "scene beyond the candidate and memory bounds (size_limit=False loads it anyway); load "
      "warnings are given as graspsim.SceneWarning. `cache_dir` keeps a one-surface object's "
      "convex decomposition between runs.");

  m.def(
      "read_poses",
      [](const SceneRef& s, const std::string& path, bool advance) {
        std::vector<std::string> warnings;
        std::vector<Candidate> poses = ReadPoseList(path, s->scene(), advance,
                                                    [&](const std::string& w) { warnings.push_back(w); });
        Warn(warnings, PyExc_UserWarning);
        return TaggedList(poses, *s);
      },
      py::arg("scene"), py::arg("path"), py::arg("advance") = false,
      "The poses of a pose list file (CSV, JSON or YAML; the format `simulate --poses` reads, docs/design.md "
      "section 6) as Candidates with their ids; `advance` is the default for poses that do not say. Raises "
      "graspsim.InputError naming the file and line.");
  m.def(
      "place",
      [](const SceneRef& s, const py::object& candidate) {
        const Candidate c = ResolveCandidate(*s, candidate);
        py::gil_scoped_release release;
        return s->Place(c);
      },
      py::arg("scene"), py::arg("candidate"),
      "The one placement stage: the rest-posture hand advanced along the candidate's approach "
      "to first contact (graspsim.Placement). `candidate` is a Candidate or its id.");

  m.def(
      "analyze",
      [](const SceneRef& s, const py::object& candidate, const Design& design) {
        const Candidate c = ResolveCandidate(*s, candidate);
        const Actuation actuation = DesignActuation(*s, design);
        QsResult r;
        {
          py::gil_scoped_release release;
          r = s->Analyze(c, actuation);
        }
        return Tagged(py::cast(std::move(r)), *s, c.id);
      },
      py::arg("scene"), py::arg("candidate"), py::arg("design") = py::none(),
      "The quasistatic analysis of one candidate (a Candidate or its id): the placement, then "
      "Algorithm 1, the GWS epsilon and, for a stable grasp under pose samples (the robust "
      "model), its pose robustness, as `simulate` does it (one function for both). `design` = (torque_ratio, "
      "stiffness_ratio) analyses the hand with those design ratios instead of its file's. "
      "Returns a graspsim.QsResult.");

  m.def(
      "analyze_all",
      [](const SceneRef& s, const py::object& candidates, int threads, const Design& design) {
        CheckThreads(threads);
        const std::vector<Candidate> cs = ResolveCandidates(*s, candidates);
        const Actuation actuation = DesignActuation(*s, design);
        std::vector<QsResult> rs;
        {
          py::gil_scoped_release release;
          rs = s->AnalyzeAll(cs, actuation, threads);
        }
        return TaggedList(rs, *s, &cs);
      },
      py::arg("scene"), py::arg("candidates") = py::none(), py::arg("threads") = 0, py::arg("design") = py::none(),
      "analyze() of every candidate (default: all of the scene's), on `threads` worker threads "
      "(0: all cores); the results in the candidates' order.");

  m.def(
      "simulate",
      [](const SceneRef& s, const py::object& candidate, const Design& design) {
        const Candidate c = ResolveCandidate(*s, candidate);
        const Actuation actuation = DesignActuation(*s, design);
        py::gil_scoped_release release;
        return s->Simulate(c, actuation);
      },
      py::arg("scene"), py::arg("candidate"), py::arg("design") = py::none(),
      "The dynamic check of one candidate on the scene's engine(s) from its placement (as `simulate` does it): the "
      "hand closes, then gravity is turned on. Returns a graspsim.DynamicResult (verdict 'held', "
      "'dropped', ...; 'no_contact' when the approach touches nothing).");

  m.def(
      "simulate_all",
      [](const SceneRef& s, const py::object& candidates, int threads, const Design& design) {
        CheckThreads(threads);
        const std::vector<Candidate> cs = ResolveCandidates(*s, candidates);
        const Actuation actuation = DesignActuation(*s, design);
        py::gil_scoped_release release;
        return s->SimulateAll(cs, actuation, threads);
      },
      py::arg("scene"), py::arg("candidates") = py::none(), py::arg("threads") = 0, py::arg("design") = py::none(),
      "simulate() of every candidate (default: all of the scene's) on `threads` worker threads "
      "(0: all cores); the results in the candidates' order.");

  m.def(
      "render",
      [](const SceneRef& s, const py::object& candidate, const py::object& analysis_object,
         const std::string& posture, const std::string& view, int width, int height, bool contacts, bool cones,
         const std::string& label) {
        const Candidate c = ResolveCandidate(*s, candidate);
        std::optional<QsResult> analysis;
        if (!analysis_object.is_none()) {
          if (!py::isinstance<QsResult>(analysis_object))
            throw py::type_error("analysis is a graspsim.QsResult, not " +
                                 std::string(py::str(py::type::of(analysis_object).attr("__name__"))));
          CheckSceneTag(analysis_object, *s, "analysis");
          if (py::hasattr(analysis_object, kSceneTag)) {
            const int of = py::tuple(analysis_object.attr(kSceneTag))[3].cast<int>();
            if (of >= 0 && of != c.id)
              throw py::value_error("the analysis is of candidate " + std::to_string(of) + ", not of candidate " +
                                    std::to_string(c.id));
          }
          analysis = analysis_object.cast<QsResult>();
        }
        if (posture != "final" && posture != "rest") throw py::value_error("posture must be 'final' or 'rest', not '" + posture + "'");
        const std::vector<std::string> views = NamedViewNames();
        if (view != "approach" && std::find(views.begin(), views.end(), view) == views.end()) {
          std::string names = "'approach'";
          for (const std::string& v : views) names += ", '" + v + "'";
          throw py::value_error("view must be one of " + names + ", not '" + view + "'");
        }
        if ((width != 0 && (width < 16 || width > 8192)) || (height != 0 && (height < 16 || height > 8192)))
          throw py::value_error("width and height must be within 16..8192 pixels");
        GraspView v;
        v.final_posture = posture == "final";
        v.view = view;
        v.width = width;
        v.height = height;
        v.contacts = contacts;
        v.cones = cones;
        v.label = label;
        Image img;
        {
          py::gil_scoped_release release;
          const QsResult r = analysis ? *analysis : s->Analyze(c, s->ActuationFor(nullptr));
          img = s->Render(c, r, v);
        }
        return ToRgbArray(img);
      },
      py::arg("scene"), py::arg("candidate"), py::arg("analysis") = py::none(), py::arg("posture") = "final",
      py::arg("view") = "approach", py::arg("width") = 0, py::arg("height") = 0, py::arg("contacts") = true,
      py::arg("cones") = false, py::arg("label") = "",
      "A picture of one grasp as an H x W x 3 uint8 array (OSMesa, off-screen): the hand on the "
      "object after the closing ('final', with its contacts and normals) or as placed ('rest'). "
      "`analysis` is the candidate's QsResult (analysed here when not given); `view` is "
      "'approach' (across the closing axis) or a named view such as 'three_quarter'; width and "
      "height default to the scene's render size; `cones` adds the friction cones, `label` a caption.");

  m.def(
      "export_gltf",
      [](const SceneRef& s, const py::object& candidate, const std::string& path,
         const std::optional<QsResult>& analysis, const std::string& posture) {
        const Candidate c = ResolveCandidate(*s, candidate);
        if (posture != "final" && posture != "rest") throw py::value_error("posture must be 'final' or 'rest', not '" + posture + "'");
        if (!IsGltfPath(path)) throw py::value_error("path must end .glb (binary glTF) or .gltf, not '" + path + "'");
        py::gil_scoped_release release;
        const QsResult r = analysis ? *analysis : s->Analyze(c, s->ActuationFor(nullptr));
        const bool final_posture = posture == "final";
        WriteGltf(GraspGltf(s->scene(), r.palm_in_object, final_posture ? r.final_q : s->scene().hand.RestPosture(),
                            final_posture ? r.contacts : std::vector<QsContact>{}, GraspGltfOptions{}),
                  path);
      },
      py::arg("scene"), py::arg("candidate"), py::arg("path"), py::arg("analysis") = py::none(),
      py::arg("posture") = "final",
      "Writes one grasp as a glTF 2.0 file (`path` ending .glb: binary, .gltf: JSON) for 3D "
      "viewers, as `render -o grasp.glb` does: nodes 'object', 'hand' with 'hand/<link>' at each "
      "link's pose, 'contacts' (spheres and normals), 'cones' (friction cones) and 'palm_frame', in "
      "the object frame (metres) under a root that turns z up into glTF's y up. The hand is after "
      "the closing ('final', with its contacts) or as placed ('rest'); `analysis` is the "
      "candidate's QsResult (analysed here when not given).");

  py::class_<SweepCell>(m, "SweepCell", "One design cell of the sweep for one object.")
      .def_readonly("object", &SweepCell::object, "The scene's name.")
      .def_readonly("torque_ratio", &SweepCell::torque_ratio, "r_distal / r_proximal.")
      .def_readonly("stiffness_ratio", &SweepCell::stiffness_ratio, "k_distal / k_proximal.")
      .def_readonly("stable", &SweepCell::stable, "Candidates with outcome 'stable'.")
      .def_readonly("candidates", &SweepCell::candidates, "Candidates analysed.")
      .def_readonly("seconds", &SweepCell::seconds, "Wall time of the cell (s).");

  py::class_<SweepResult>(m, "SweepResult", "The design sweep's cells, counts and best cell (docs/design.md section 8).")
      .def_readonly("cells", &SweepResult::cells, "Every cell, object-major, then torque, then stiffness.")
      .def_readonly("objects", &SweepResult::objects, "The scenes' names.")
      .def_property_readonly("torque", [](const SweepResult& r) { return py::array_t<double>(r.torque.size(), r.torque.data()); },
                             "Torque ratios, shape (T,).")
      .def_property_readonly("stiffness", [](const SweepResult& r) { return py::array_t<double>(r.stiffness.size(), r.stiffness.data()); },
                             "Stiffness ratios, shape (S,).")
      .def_property_readonly("stable", &SweepCounts, "Stable counts, shape (objects, T, S), int.")
      .def_readonly("candidates", &SweepResult::candidates, "Candidates per object.")
      .def_property_readonly("best", [](const SweepResult& r) { return std::make_pair(r.best.best_torque_ratio, r.best.best_stiffness_ratio); },
                             "(torque_ratio, stiffness_ratio) of the best average of the per-object normalized counts.")
      .def_property_readonly("best_average", [](const SweepResult& r) { return r.best.best_average; },
                             "That average (1 when every object peaks there).")
      .def_readonly("seconds", &SweepResult::seconds, "Wall time of the cells run (s).");

  m.def("sweep", &Sweep, py::arg("scenes"), py::arg("torque") = std::make_tuple(0.2, 1.0, 0.2),
        py::arg("stiffness") = std::make_tuple(0.1, 1.0, 0.1), py::arg("candidates") = 400, py::arg("threads") = 0,
        py::arg("out_dir") = py::none(), py::arg("fresh") = false, py::arg("progress") = false,
        "The design sweep of the paper's Fig. 2 (the `sweep` tool's): for every (torque ratio, "
        "stiffness ratio) cell of the (start, stop, step) ranges, the stable grasps among "
        "`candidates` fixed candidates per scene, on `threads` worker threads (0: all cores). With "
        "`out_dir` the state is saved there after each cell and a rerun resumes (unless `fresh`), "
        "and the tool's outputs (sweep.csv, sweep.json, heatmaps, best.txt) are written there; "
        "without it a temporary folder is used and removed. Returns a graspsim.SweepResult.");

  m.def("sweep_candidates", [](const SceneRef& s, int count) { return TaggedList(SweepCandidates(s->scene(), s->options().planner, count), *s); },
        py::arg("scene"), py::arg("count"),
        "The `count` candidates the sweep analyses for this scene (evenly chosen, from a finer grid "
        "when the scene's has fewer).");

  m.def("view_names", []() {
        std::vector<std::string> v{"approach"};
        for (const std::string& n : NamedViewNames()) v.push_back(n);
        return v;
      }, "The views render() accepts.");
}
