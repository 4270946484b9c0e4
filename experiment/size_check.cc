#include "experiment/size_check.h"

#include <cstdio>

#include "core/candidates.h"
#include "core/error.h"
#include "experiment/pipeline.h"

namespace graspsim {
namespace {

// Heap of one candidate's record beyond its struct (the closing's events, contacts, the dynamic
// check's traces), bytes: the order measured on the shipped scenes, rounded up.
constexpr double kRecordHeapBytes = 16e3;
// The object's geometry per mesh triangle, bytes: the mesh, its BVH and distance structures and
// the convex decomposition's working graph (HACD), rounded up.
constexpr double kBytesPerTriangle = 2e3;

std::string Count(double v) {
  char buf[32];
  std::snprintf(buf, sizeof(buf), v < 1e7 ? "%.0f" : "%.3g", v);
  return buf;
}

std::string Megabytes(double bytes) {
  char buf[32];
  std::snprintf(buf, sizeof(buf), "%.0f MB", bytes / 1e6);
  return buf;
}

}  // namespace

SizeEstimate EstimateSize(const Scene& scene, const PlannerOptions& planner) {
  SizeEstimate e;
  e.candidates = CandidateCount(scene, planner);
  e.candidate_bytes = e.candidates * (sizeof(CandidateRecord) + sizeof(Candidate) + kRecordHeapBytes);
  e.object_bytes = kBytesPerTriangle * scene.object.mesh.NumTriangles();
  return e;
}

std::string SizeEstimateText(const SizeEstimate& e) {
  return Count(e.candidates) + " candidates, memory estimate " + Megabytes(e.Bytes()) + " (" +
         Megabytes(e.candidate_bytes) + " for the candidates, " + Megabytes(e.object_bytes) +
         " for the object); bounds " + Count(kMaxCandidates) + " candidates and " + Megabytes(kMaxEstimatedBytes);
}

void CheckSize(const Scene& scene, const PlannerOptions& planner) {
  const SizeEstimate e = EstimateSize(scene, planner);
  if (e.WithinBounds()) return;
  const Vec3 size = scene.object.bbox.Size();
  char object[160];
  std::snprintf(object, sizeof(object), "the object is %.3g x %.3g x %.3g m (object.scale %g)", size.x(), size.y(),
                size.z(), scene.object.scale);
  char spacing[64];
  std::snprintf(spacing, sizeof(spacing), "%g m", planner.spacing);
  throw InputError(scene.path, std::string("too large to run: ") + SizeEstimateText(e) + "; " + object +
                                   ", planner.spacing " + spacing +
                                   ". A mesh in other units needs object.scale (0.001 for millimetres); a coarser "
                                   "planner.spacing makes fewer candidates; --no-size-limit (simulate) or "
                                   "size_limit=False (Python) runs it anyway");
}

}  // namespace graspsim
