// The qhull adapter: qhull types stay in this file.
#include "quasistatic/gws.h"

#include <libqhullcpp/Qhull.h>
#include <libqhullcpp/QhullError.h>
#include <libqhullcpp/QhullFacet.h>
#include <libqhullcpp/QhullFacetList.h>
#include <libqhullcpp/QhullHyperplane.h>

#include <Eigen/SVD>
#include <algorithm>
#include <limits>
#include <sstream>
#include <stdexcept>

#include "quasistatic/friction.h"

namespace graspsim {
namespace {

constexpr double kRankTolerance = 1e-9;  // singular values below this x the largest count as zero

// The unit-normal-force wrenches of every cone edge: the GWS's generators (6 x contacts*k).
Mat6X EdgeWrenches(const std::vector<GwsContact>& contacts, const Vec3& com, double rho, int k) {
  Mat6X w(6, static_cast<Eigen::Index>(contacts.size()) * k);
  for (size_t i = 0; i < contacts.size(); ++i) {
    const GwsContact& c = contacts[i];
    w.middleCols(static_cast<Eigen::Index>(i) * k, k) =
        ContactWrenches(FrictionEdges(c.normal, c.mu, k), c.point, com, rho);
  }
  return w;
}

// Dimension of the affine hull of the wrenches: their hull is flat, and no point is strictly
// inside it, unless this is 6. (Contacts that all push along one normal give 5: f.n = 1 for all.)
int AffineDimension(const Mat6X& w) {
  const Mat6X centred = w.colwise() - w.rowwise().mean();
  const Eigen::JacobiSVD<Mat6X> svd(centred);  // singular values to ~1e-16 of the largest
  const VecX s = svd.singularValues();
  int rank = 0;
  for (Eigen::Index i = 0; i < s.size(); ++i) rank += s(i) > kRankTolerance * s(0);
  return rank;
}

// Smallest -offset over the hull's facets (facet planes n.x + offset = 0, outward unit n), so the
// distance from the origin to the nearest facet plane when the origin is inside; throws on failure.
double NearestFacet(const Mat6X& w, const char* options, int* facets, double* distance_tolerance) {
  orgQhull::Qhull qhull;
  std::ostringstream messages;
  qhull.setErrorStream(&messages);
  qhull.setOutputStream(&messages);
  qhull.runQhull("gws", 6, static_cast<int>(w.cols()), w.data(), options);
  double nearest = std::numeric_limits<double>::infinity();
  *facets = 0;
  for (const orgQhull::QhullFacet& f : qhull.facetList()) {
    nearest = std::min(nearest, -f.hyperplane().offset());
    ++*facets;
  }
  *distance_tolerance = qhull.distanceEpsilon();
  return nearest;
}

}  // namespace

GwsResult ComputeGwsEpsilon(const std::vector<GwsContact>& contacts, const Vec3& com, double rho,
                            int friction_edges) {
  if (!(rho > 0.0)) throw std::invalid_argument("GWS epsilon: rho must be > 0");
  GwsResult r;
  if (contacts.empty()) {
    r.message = "no contacts";
    return r;
  }
  const Mat6X w = EdgeWrenches(contacts, com, rho, friction_edges);
  r.num_wrenches = static_cast<int>(w.cols());
  const int rank = AffineDimension(w);
  if (rank < 6) {
    r.message = "the wrenches span " + std::to_string(rank) + " of 6 dimensions (a flat hull)";
    return r;
  }
  double nearest = 0.0, tolerance = 0.0;
  // QJ: joggled input (~1e-11 relative), so every facet is a simplex and no merging is needed:
  // robust to the coplanar generators of symmetric grasps and 2-3x faster in 6-d than merging;
  // deterministic (fixed seed). Should it fail, qhull's default exact merging (Qx) is tried.
  try {
    nearest = NearestFacet(w, "QJ", &r.num_facets, &tolerance);
  } catch (const std::exception&) {
    try {
      nearest = NearestFacet(w, "Qx", &r.num_facets, &tolerance);
    } catch (const std::exception& e) {
      r.num_facets = 0;
      r.message = std::string("qhull failed: ") + e.what();
      return r;
    }
  }
  // Strictly inside: beyond qhull's distance round-off and the joggle (~1e-11 of the wrenches' size).
  const double size = w.colwise().norm().maxCoeff();
  r.origin_inside = nearest > std::max(tolerance, 1e-10 * size);
  r.epsilon = r.origin_inside ? nearest : 0.0;
  if (!r.origin_inside) r.message = "the origin is not strictly inside the wrench hull";
  return r;
}

}  // namespace graspsim
