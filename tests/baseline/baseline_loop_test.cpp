// The loop with a baseline planner (issue 16): explore --planner <name> on
// the generated `small` scene seed 1, twice at the same time. Each run must
//  - stop by `terminated` (the planner had nothing left) with strict
//    coverage >= 90 % (metrics.json "coverage", the figure explore
//    reports); nbv may also stop with "unobservable frontier left" (its
//    rule 4: no view gains g_zero while reachable floor still borders
//    unknown columns, which it reports instead of calling it done);
//  - record its planner in the summary and in run.json;
//  - be deterministic: both runs print the same summary and write the same
//    path.tum, camera.tum and map.ot, byte for byte, and the same
//    timeline.csv but for its wall-clock columns;
//  - keep the robot disc clear of the ground truth's occupied cells (the
//    whole squares) at every pose and every 1 cm between poses.
// The planner is chosen by the test's name (gtest filter, CMakeLists).

#include <gtest/gtest.h>

#include <future>
#include <nlohmann/json.hpp>
#include <sstream>
#include <string>
#include <vector>

#include "io/floor_map.h"
#include "io/tum_trajectory.h"
#include "support/ground_truth_clearance.h"
#include "support/test_support.h"

namespace ts {
namespace {

using testing::quote;
using testing::read_file;
using testing::TempDir;

constexpr double kFetchRadius = 0.28;  // data/robots/fetch.json

void check_planner(const std::string& planner,
                   const std::string& other_stop = "") {
  TempDir dir;
  // Each run in a folder of its own, writing `run` there: the same
  // command line, so that even the provenance lines agree.
  auto run = [&](const std::string& name) {
    testing::run("mkdir -p " + quote(dir.file(name)));
    return testing::run("cd " + quote(dir.file(name)) + " && " +
                        quote(testing::tool_path("explore")) +
                        " -q --planner " + planner +
                        " --preset small --scene-seed 1 -o run");
  };
  auto a = std::async(std::launch::async, run, "a");
  auto b = std::async(std::launch::async, run, "b");
  const testing::CommandResult ra = a.get(), rb = b.get();
  ASSERT_EQ(ra.status, 0) << ra.err;
  ASSERT_EQ(rb.status, 0) << rb.err;
  const nlohmann::json summary = nlohmann::json::parse(ra.out);
  EXPECT_EQ(summary["planner"], planner);
  const std::string stop = summary["stop_reason"];
  EXPECT_TRUE(stop == "terminated" ||
              (!other_stop.empty() && stop == other_stop))
      << ra.out;
  const nlohmann::json run_json =
      nlohmann::json::parse(read_file(dir.file("a/run/run.json")));
  EXPECT_EQ(run_json["planner"], planner);
  const nlohmann::json metrics =
      nlohmann::json::parse(read_file(dir.file("a/run/metrics.json")));
  EXPECT_GE(metrics["coverage"]["rate"].get<double>(), 0.90) << ra.out;
  // Deterministic.
  EXPECT_EQ(ra.out, rb.out);
  for (const char* f : {"path.tum", "camera.tum", "map.ot", "timeline.csv"}) {
    std::string fa = read_file(dir.file(std::string("a/run/") + f)),
                fb = read_file(dir.file(std::string("b/run/") + f));
    if (std::string(f) == "timeline.csv") {
      // Without the wall-clock columns (field_ms .. other_ms, 9-12, and
      // the parts floor_ms .. output_ms, 27-41).
      auto strip = [](const std::string& text) {
        std::string out, line;
        std::istringstream in(text);
        while (std::getline(in, line)) {
          std::vector<std::string> cells;
          std::string cell;
          std::istringstream l(line);
          while (std::getline(l, cell, ',')) cells.push_back(cell);
          for (std::size_t k = 0; k < cells.size(); ++k)
            if (((k < 8 || k > 11) && k < 26) || line[0] == '#')
              out += cells[k] + ",";
          out += "\n";
        }
        return out;
      };
      fa = strip(fa);
      fb = strip(fb);
    }
    EXPECT_TRUE(fa == fb) << f << " differs";
  }
  // No collision with the ground truth.
  const FloorMap truth = read_floor_map(dir.file("a/run/scene/floor.yaml"));
  const std::vector<StampedPose> path = read_tum(dir.file("a/run/path.tum"));
  ASSERT_GT(path.size(), 10u);
  const testing::PathClearance worst = testing::path_clearance(truth, path);
  EXPECT_GE(worst.metres, kFetchRadius)
      << "at pose " << worst.pose << " t = " << path[worst.pose].time;
  std::cerr << planner << ": " << ra.out << "\nclearance " << worst.metres
            << " m\n";
}

TEST(BaselineLoop, Frontier) { check_planner("frontier"); }
TEST(BaselineLoop, Harmonic) { check_planner("harmonic"); }
TEST(BaselineLoop, Potential) { check_planner("potential"); }
TEST(BaselineLoop, Nbv) {
  check_planner("nbv", "stop rule with unobservable frontier left");
}

}  // namespace
}  // namespace ts
