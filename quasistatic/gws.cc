// The qhull adapter: qhull types stay in this file.
#include "quasistatic/gws.h"

#include <libqhullcpp/Qhull.h>
#include <libqhullcpp/QhullError.h>
#include <libqhullcpp/QhullFacet.h>
#include <libqhullcpp/QhullFacetList.h>
#include <libqhullcpp/QhullHyperplane.h>

#include <Eigen/Eigenvalues>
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

// Dimension of the span of the wrenches (6 needed for the origin to be interior).
int WrenchRank(const Mat6X& w) {
  const Eigen::SelfAdjointEigenSolver<Eigen::Matrix<double, 6, 6>> eig(w * w.transpose());
  const Vec6 s = eig.eigenvalues().cwiseMax(0.0).cwiseSqrt();
  int rank = 0;
  for (int i = 0; i < 6; ++i) rank += s(i) > kRankTolerance * s.maxCoeff();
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
  const int rank = WrenchRank(w);
  if (rank < 6) {
    r.message = "the wrenches span " + std::to_string(rank) + " of 6 dimensions";
    return r;
  }
  double nearest = 0.0, tolerance = 0.0;
  try {
    nearest = NearestFacet(w, "Qt", &r.num_facets, &tolerance);  // merged coplanar facets, triangulated
  } catch (const std::exception& first) {
    try {
      nearest = NearestFacet(w, "QJ", &r.num_facets, &tolerance);  // joggled input: simplicial facets
    } catch (const std::exception& e) {
      r.num_facets = 0;
      r.message = std::string("qhull failed: ") + e.what();
      return r;
    }
  }
  r.origin_inside = nearest > std::max(tolerance, 1e-12);
  r.epsilon = r.origin_inside ? nearest : 0.0;
  if (!r.origin_inside) r.message = "the origin is not strictly inside the wrench hull";
  return r;
}

}  // namespace graspsim
