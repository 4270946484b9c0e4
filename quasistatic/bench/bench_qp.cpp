// Times the contact-force QP on realistic problems: a 4-finger x 2-joint tendon hand (SDM-like
// moment arms and springs) holding a sphere with 3..8 contacts of 8 friction edges each.
// Prints figures only. Usage: bench_qp [problems_per_size (default 200)] [configuration: only that one]
// With BENCH_DUMP=<dir>, the QPs that end in an error are written there as JSON.
#include <algorithm>
#include <chrono>
#include <ctime>
#include <cstdio>
#include <cstdlib>
#include <random>
#include <string>
#include <thread>
#include <vector>

#include "quasistatic/contact_qp.h"
#include "quasistatic/friction.h"
#include "quasistatic/gws.h"

namespace graspsim {
namespace {

constexpr int kEdges = 8;
constexpr double kRadius = 0.04;     // object: a sphere (m), com at the origin
constexpr double kProximal = 0.07;   // link lengths (m)
constexpr double kMomentArm[2] = {0.010, 0.006};  // r_j (m)
constexpr double kStiffness[2] = {0.25, 0.15};    // k_j (N m / rad)

// One random closing event: contacts on the links of four fingers wrapped around a sphere. With
// `feasible`, the joint torques are replaced by those of random edge forces (a QP known feasible,
// like most of the analyzer's); otherwise they come from the tendon and springs (mostly slip).
QpProblem RandomGrasp(int contacts, bool feasible, std::mt19937* rng) {
  std::uniform_real_distribution<double> uni(0.0, 1.0);
  const double alpha = 5.0 + 35.0 * uni(*rng);  // tendon force (N)
  std::vector<Vec3> joint_origin(8), joint_axis(8);
  for (int f = 0; f < 4; ++f) {
    const double phi = kPi / 2 * f + 0.2 * (uni(*rng) - 0.5);
    const Vec3 u(std::cos(phi), std::sin(phi), 0.0);
    joint_axis[2 * f] = joint_axis[2 * f + 1] = Vec3(-std::sin(phi), std::cos(phi), 0.0);
    joint_origin[2 * f] = 0.06 * u - Vec3(0, 0, 0.05);
    joint_origin[2 * f + 1] = joint_origin[2 * f] + kProximal * Vec3(-0.3 * u.x(), -0.3 * u.y(), 0.95).normalized();
  }
  const int n = contacts * kEdges;
  QpProblem p;
  p.G.resize(6, n);
  MatX torque = MatX::Zero(8, n);
  std::vector<bool> used(8, false);
  for (int c = 0; c < contacts; ++c) {
    const int finger = c % 4;
    const int link = (c / 4 + (uni(*rng) < 0.5)) % 2;  // 0 proximal, 1 distal
    const double phi = kPi / 2 * finger + 0.3 * (uni(*rng) - 0.5);
    const double elevation = (link == 0 ? -0.4 : 0.4) + 0.3 * (uni(*rng) - 0.5);
    const Vec3 point = kRadius * Vec3(std::cos(elevation) * std::cos(phi), std::cos(elevation) * std::sin(phi), std::sin(elevation));
    const Mat3X edges = FrictionEdges(-point, 1.0, kEdges);
    p.G.middleCols(c * kEdges, kEdges) = ContactWrenches(edges, point, Vec3::Zero(), kRadius);
    for (int j = 2 * finger; j <= 2 * finger + link; ++j) {  // joints upstream of the link
      const Vec3 lever = joint_axis[j].cross(point - joint_origin[j]);  // J_ij = z_j x (p_i - o_j)
      torque.block(j, c * kEdges, 1, kEdges) = lever.transpose() * edges;
      used[j] = true;
    }
  }
  std::vector<int> rows;
  for (int j = 0; j < 8; ++j) if (used[j]) rows.push_back(j);
  p.Aeq.resize(rows.size(), n);
  p.beq.resize(rows.size());
  for (size_t r = 0; r < rows.size(); ++r) {
    const int j = rows[r];
    const double deflection = 0.2 + 0.8 * uni(*rng);  // theta - theta0 (rad)
    p.Aeq.row(r) = torque.row(j);
    p.beq(r) = kMomentArm[j % 2] * alpha - kStiffness[j % 2] * deflection;  // eq. (1)
  }
  if (feasible) {
    VecX beta(n);
    for (int i = 0; i < n; ++i) beta(i) = uni(*rng) < 0.5 ? 0.0 : uni(*rng);
    const VecX tau = p.Aeq * beta;
    p.beq = tau * (p.beq.norm() / std::max(tau.norm(), 1e-12));
  }
  p.Ain.resize(0, n);
  p.bin.resize(0);
  return p;
}

struct Figures {
  std::vector<double> ms, cpu_ms;
  std::vector<int> iterations;
  int optimal = 0, infeasible = 0, error = 0, fallbacks = 0;
  std::string first_error;
};

double Percentile(std::vector<double> v, double q) {
  std::sort(v.begin(), v.end());
  return v.empty() ? 0.0 : v[std::min(v.size() - 1, static_cast<size_t>(q * v.size()))];
}

// CPU time of the calling thread (ms): figures that hold on a loaded machine.
double ThreadCpuMs() {
  timespec t;
  clock_gettime(CLOCK_THREAD_CPUTIME_ID, &t);
  return t.tv_sec * 1e3 + t.tv_nsec * 1e-6;
}

Figures Time(const std::vector<QpProblem>& problems, const QpOptions& options) {
  static const char* dump_dir = std::getenv("BENCH_DUMP");
  ContactQpSolver solver(options);
  Figures f;
  for (const QpProblem& p : problems) {
    const double c0 = ThreadCpuMs();
    const auto t0 = std::chrono::steady_clock::now();
    const QpResult r = solver.Solve(p);
    f.ms.push_back(std::chrono::duration<double, std::milli>(std::chrono::steady_clock::now() - t0).count());
    f.cpu_ms.push_back(ThreadCpuMs() - c0);
    f.iterations.push_back(r.iterations);
    (r.status == QpStatus::kOptimal ? f.optimal : r.status == QpStatus::kInfeasible ? f.infeasible : f.error)++;
    if (r.status == QpStatus::kError && f.error == 1) f.first_error = r.message;
    f.fallbacks += r.status == QpStatus::kOptimal && r.steps > 1;
    if (dump_dir && r.status == QpStatus::kError) {
      WriteQpJson(std::string(dump_dir) + "/qp_error_" + std::to_string(f.error) + ".json", 0, 0, "closing", 0.0, p, r);
    }
  }
  return f;
}

void Print(const char* label, const std::string& set, const Figures& f) {
  std::vector<double> it(f.iterations.begin(), f.iterations.end());
  double total = 0.0;
  for (double t : f.cpu_ms) total += t;
  std::printf("%-18s %-14s wall median %6.2f p90 %6.2f ms | cpu median %6.2f p90 %6.2f mean %6.2f ms | iterations median %2.0f p90 %2.0f"
              " | optimal %3d (%d after step 1) infeasible %3d error %d\n",
              label, set.c_str(), Percentile(f.ms, 0.5), Percentile(f.ms, 0.9), Percentile(f.cpu_ms, 0.5),
              Percentile(f.cpu_ms, 0.9), total / f.cpu_ms.size(), Percentile(it, 0.5), Percentile(it, 0.9), f.optimal,
              f.fallbacks, f.infeasible, f.error);
  if (!f.first_error.empty()) std::printf("    first error: %s\n", f.first_error.c_str());
}

// Two threads, one solver each, solving the same problem list; wall time per QP.
double TwoThreadMsPerQp(const std::vector<QpProblem>& problems, const QpOptions& options) {
  const auto t0 = std::chrono::steady_clock::now();
  std::vector<std::thread> threads;
  for (int t = 0; t < 2; ++t) threads.emplace_back([&] { Time(problems, options); });
  for (auto& t : threads) t.join();
  return std::chrono::duration<double, std::milli>(std::chrono::steady_clock::now() - t0).count() / (2.0 * problems.size());
}

// GWS epsilon of random contact sets on the sphere (the analyzer computes one per final grasp).
void TimeGws(int count, std::mt19937* rng) {
  std::uniform_real_distribution<double> uni(-1.0, 1.0);
  for (int contacts = 3; contacts <= 8; ++contacts) {
    std::vector<double> ms;
    int inside = 0;
    for (int i = 0; i < count; ++i) {
      std::vector<GwsContact> set;
      for (int c = 0; c < contacts; ++c) {
        const Vec3 p = kRadius * Vec3(uni(*rng), uni(*rng), uni(*rng)).normalized();
        set.push_back({p, -p.normalized(), 1.0});
      }
      const double c0 = ThreadCpuMs();
      inside += ComputeGwsEpsilon(set, Vec3::Zero(), kRadius, kEdges).origin_inside;
      ms.push_back(ThreadCpuMs() - c0);
    }
    std::printf("gws epsilon  %d contacts x %d edges: cpu median %6.2f p90 %6.2f ms | origin inside %d of %d\n",
                contacts, kEdges, Percentile(ms, 0.5), Percentile(ms, 0.9), inside, count);
  }
}

}  // namespace
}  // namespace graspsim

int main(int argc, char** argv) {
  using namespace graspsim;
  const int count = argc > 1 ? std::atoi(argv[1]) : 200;
  std::mt19937 rng(7);
  struct Config { const char* label; QpOptions options; };
  QpOptions dense, dense_mehrotra, mumps;
  dense_mehrotra.mehrotra = true;
  mumps.linear_solver = QpOptions::LinearSolver::kMumps;
  std::vector<Config> configs = {{"dense-ldl", dense}, {"dense-ldl+mehrotra", dense_mehrotra}, {"mumps", mumps}};
  if (argc > 2) {
    const std::string only = argv[2];
    configs.erase(std::remove_if(configs.begin(), configs.end(), [&](const Config& c) { return only != c.label; }), configs.end());
  }
  std::vector<QpProblem> all;
  for (bool feasible : {true, false}) {
    for (int contacts = 3; contacts <= 8; ++contacts) {
      std::vector<QpProblem> problems;
      for (int i = 0; i < count; ++i) problems.push_back(RandomGrasp(contacts, feasible, &rng));
      const std::string set = std::to_string(contacts) + (feasible ? " c feasible" : " c tendon");
      for (const Config& c : configs) Print(c.label, set, Time(problems, c.options));
      all.insert(all.end(), problems.begin(), problems.end());
    }
  }
  std::printf("\nall %zu problems, single thread:\n", all.size());
  for (const Config& c : configs) Print(c.label, "all", Time(all, c.options));
  std::printf("\ntwo threads (one solver each), wall ms per QP:\n");
  for (const Config& c : configs) std::printf("%-22s %.3f ms\n", c.label, TwoThreadMsPerQp(all, c.options));
  std::printf("\n");
  TimeGws(count, &rng);
  return 0;
}
