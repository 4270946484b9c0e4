// The grasp-planning experiment of the paper's section IV-A (docs/design.md section 8): candidates
// -> placement and quasistatic analysis of all (parallel) -> sort by quality -> the top stable grasps with
// epsilon >= epsilon_min -> dynamic check of the top and of every candidate -> Table II.
#pragma once

#include <string>
#include <utility>
#include <vector>

#include "core/candidates.h"
#include "core/option_names.h"
#include "core/scene.h"
#include "dynamics/dynamic_grasp.h"
#include "quasistatic/grasp_analysis.h"

namespace graspsim {

struct PipelineOptions {
  enum class DynamicsMode { kNone, kTop, kAll };  // named "none", "top", "all" (--dynamics)
  DynamicsMode dynamics{DynamicsMode::kAll};  // kAll: every candidate (for %G-S), as the paper
  int threads{0};                             // 0: all cores
  int limit{-1};                              // analyse only the first `limit` candidates (-1: all)
  int only_candidate{-1};                     // analyse only this candidate id (-1: all)
  std::string dump_qp_dir;                    // every QP as JSON there, when set
  bool quiet{false};                          // no progress on stderr
  std::string cache_dir;                      // where surface objects' decompositions are cached
                                              // (empty: computed every run)
  bool variants{false};                       // with dynamics kAll: score the model variants of
                                              // experiment/fidelity.h against the dynamic verdicts
  std::vector<Candidate> poses;               // given poses (core/given_poses.h): analysed instead of
                                              // the bounding box's candidates, their ids kept
  std::string poses_source;                   // where they came from ("--pose", a pose list's path)
  bool size_limit{true};                      // refuse a scene beyond experiment/size_check.h's bounds
  double record_hz{0.0};                      // > 0: the dynamic runs are recorded at this rate
                                              // (GraspSimulator::Record, DynamicResult::samples; each
                                              // engine's with engine both) and those of the top grasps
                                              // and of the misses (MissesScore) kept, the others not
};

template <>
const std::vector<OptionName<PipelineOptions::DynamicsMode>>& OptionNames<PipelineOptions::DynamicsMode>();

struct CandidateRecord {
  Candidate candidate;
  Placement placement;  // the one placement both analyses start from
  QsResult qs;
  bool has_dynamics{false};
  DynamicResult dyn;
  int rank{-1};  // 1-based rank among the top stable grasps, -1 when not in the top
};

struct ConfusionMatrix {
  int stable_held{0};      // quasistatic stable, dynamics held (true positive)
  int stable_dropped{0};   // stable but not held (false positive)
  int unstable_held{0};    // not stable but held (false negative)
  int unstable_dropped{0}; // neither (true negative)
  double Precision() const;
  double Recall() const;
  int Total() const { return stable_held + stable_dropped + unstable_held + unstable_dropped; }
  void Add(bool stable, bool held) {
    (stable ? (held ? stable_held : stable_dropped) : (held ? unstable_held : unstable_dropped))++;
  }
  ConfusionMatrix& operator+=(const ConfusionMatrix& o);
};

// A candidate whose dynamic verdict a model variant's quasistatic verdict gets wrong, with the
// variant's own analysis of it.
struct VerdictMiss {
  int record{-1};  // index into the run's records
  QsResult qs;     // the variant's analysis
};

// A model variant's quasistatic verdicts on the run's candidates against the run's dynamic
// verdicts (experiment/fidelity.h), under each ground truth of experiment/ground_truth.h.
struct VariantScore {
  std::string name;
  int stable{0};               // candidates the variant calls stable
  ConfusionMatrix confusion;   // against the lead ground truth: the consensus with both engines
                               // (uncertain candidates left out), else the one engine's verdict
  std::string engine;          // whose verdicts: "bullet", "mujoco", "both" ("mixed" over runs; "" none)
  bool both_engines{false};    // every candidate scored ran on both engines: per_engine is filled
  ConfusionMatrix per_engine[2];  // against Bullet alone, MuJoCo alone (uncertain candidates included)
  int uncertain{0};            // candidates the engines disagree on, left out of `confusion`
  std::vector<ConfusionMatrix> firmness;  // per FirmnessThresholds(): the lead ground truth with only
                                          // the holds below that firmness counted as held
  int top{0};                  // the variant's own top grasps (its ranking)
  int top_held{0};             // of those, held under the lead ground truth
  int top_uncertain{0};        // of those, uncertain (counted as not held)
  int robust_stable{0};        // stable with robustness computed and equal to 1
  int robust_stable_held{0};   // of those, held
  double qs_cpu_seconds{0.0};  // summed per-candidate time of the variant's analysis
  double median_seconds{0.0};  // median per-candidate time of the variant's analysis
  bool reused{false};          // the run's own analysis (same parameters), not run again
  // (figure, held) of the candidates with a dynamic verdict where the figure was computed: the
  // weight margin (the weight stage's variants), the pose robustness (those with pose samples).
  std::vector<std::pair<double, bool>> margin_held;
  std::vector<std::pair<double, bool>> robustness_held;
  // The first misses: stable but not held in the variant's ranking order, held but not stable
  // from the firmest hold (the smallest motion in the dynamic check) on; at most kVerdictMisses each.
  std::vector<VerdictMiss> stable_dropped;
  std::vector<VerdictMiss> unstable_held;
  static constexpr int kVerdictMisses = 3;
  double Accuracy() const {
    return confusion.Total() > 0 ? double(confusion.stable_held + confusion.unstable_dropped) / confusion.Total() : 0.0;
  }
};

// Engine both: each engine's own verdicts over the candidates with a dynamic verdict.
struct EngineAgreement {
  int checked{0};                 // candidates run on both engines
  int agree{0};                   // both held, or neither
  int held[2]{0, 0};              // held by Bullet, by MuJoCo
  double cpu_seconds[2]{0.0, 0.0};// summed thread CPU time of the Bullet runs, of the MuJoCo runs
  std::vector<int> uncertain;     // candidate ids the engines disagree on (verdict `uncertain`)
  ConfusionMatrix confusion[2];   // the run's quasistatic verdict against Bullet alone, MuJoCo alone
  double Rate() const { return checked > 0 ? static_cast<double>(agree) / checked : 0.0; }
};

struct SceneRun {
  std::string name;
  std::vector<CandidateRecord> records;  // every candidate generated (no_contact included)
  std::vector<int> top;                  // indices into records, best first
  int num_generated{0};                  // candidates generated on the bounding box (0 for given poses)
  int num_given{0};                      // given poses (PipelineOptions::poses)
  std::string poses_source;              // their source
  int num_touching{0};                   // #G: those whose approach touched the object
  int num_stable{0};
  int num_dyn_checked{0};                // #G candidates with a dynamic verdict
  int num_dyn_held{0};
  int num_top_held{0};
  double qs_seconds{0.0};                // wall time of the quasistatic stage (QS-time)
  double dyn_seconds{0.0};               // wall time of the dynamic stage
  double qs_cpu_seconds{0.0};            // sum over candidates
  double dyn_cpu_seconds{0.0};
  ConfusionMatrix confusion;             // over candidates with both verdicts, against the lead ground
                                         // truth (with both engines the consensus: uncertain left out)
  EngineAgreement engines;               // dynamics.engine both only (else checked == 0)
  int threads{1};
  int decomposition_parts{0};            // a surface object's convex pieces (0: convex parts)
  double decomposition_deviation{0.0};   // m, largest mesh-vertex distance to their union's surface
  double decomposition_bound{0.0};       // m, the deviation's bound (DeviationBound)
  std::string decomposition_warning;     // DeviationWarning: "" when within the bound
  bool decomposition_from_cache{false};
  double decomposition_seconds{0.0};     // compute or cache-load time
  std::vector<MeshPart> decomposition_hulls;  // a surface object's dynamics body, when the run built it
  std::vector<VariantScore> variants;    // options.variants with dynamics kAll (else empty)
  double GSuccess() const;               // %G-S as a fraction
  double QsSuccess() const;              // %QS-S as a fraction
};

// Runs the experiment on one scene under the run's options (`run`, e.g. a SceneFile's). Throws
// std::invalid_argument for options that are not valid, and on internal failure; a failed
// candidate (solver or simulation error) is recorded as such.
SceneRun RunScene(const Scene& scene, const RunOptions& run, const PipelineOptions& options);

}  // namespace graspsim
