// compare_results: whether two results.json files give the same results.
//
//   compare_results EXPECTED.json ACTUAL.json [--tolerance REL]
//
// Timings and the software version are not compared; the parameters object may gain keys, and
// so may the derived figures added since (report/results_compare.h): a held verdict's firmness,
// a two-engine run's per-engine confusion matrices and uncertain count.
// Prints each difference with its JSON path. Exit codes: 0 the same, 3 different, 2 bad input.
#include <CLI/CLI.hpp>

#include <fstream>
#include <iostream>
#include <sstream>

#include "core/error.h"
#include "tools/cli.h"
#include "report/results_compare.h"

namespace graspsim {
namespace {

std::string ReadAll(const std::string& path) {
  std::ifstream in(path);
  if (!in) throw InputError(path, "cannot open file");
  std::stringstream s;
  s << in.rdbuf();
  return s.str();
}

int Main(int argc, char** argv) {
  CLI::App app{"graspsim compare_results: do two results.json files give the same results?"};
  std::string expected, actual;
  double tolerance = 0.0;
  app.add_option("expected", expected, "the reference results.json")->required();
  app.add_option("actual", actual, "the results.json to check")->required();
  app.add_option("--tolerance", tolerance, "relative tolerance on numbers (default 0: bit-identical)")
      ->check(CLI::NonNegativeNumber);
  if (const std::optional<int> code = ParseCommandLine(&app, argc, argv)) return *code;
  const std::string a = ReadAll(expected), b = ReadAll(actual);
  std::vector<std::string> diffs;
  try {
    diffs = CompareResults(a, b, tolerance);
  } catch (const std::invalid_argument& e) {
    throw InputError(expected + " / " + actual, e.what());
  }
  for (const std::string& d : diffs) std::cout << d << "\n";
  std::cout << (diffs.empty() ? "same results\n" : "results differ\n");
  return diffs.empty() ? 0 : 3;
}

}  // namespace
}  // namespace graspsim

int main(int argc, char** argv) {
  return graspsim::RunTool("compare_results", [&] { return graspsim::Main(argc, argv); });
}
