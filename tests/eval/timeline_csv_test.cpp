// timeline.csv (io/timeline_csv.h): exact round trip, the written text, and
// the reader's and writer's error paths (header, field count, numbers,
// order, ranges); the path writer is atomic.

#include "io/timeline_csv.h"

#include <gtest/gtest.h>

#include <cmath>
#include <sstream>

#include "core/error.h"
#include "support/test_support.h"

namespace ts {
namespace {

std::vector<TimelineRow> sample() {
  std::vector<TimelineRow> rows;
  for (int t = 0; t < 12; ++t) {
    TimelineRow r;
    r.step = t;
    r.time_s = 4.0 * (t + 1);
    r.coverage = 1.0 - 1.0 / (t + 1.3);
    r.entropy_bits = 1e5 / (t + 1) + 0.1;
    r.travel_m = 1.2 * t + 1.0 / 3.0;
    r.degenerate_points = 3 + t % 4;
    r.wedges = 1 + t % 3;
    r.trisectors = r.degenerate_points - r.wedges;
    r.field_ms = 812.25 + t;
    r.path_ms = 3.0e-3 * t;
    r.trajectory_ms = 99.0 / 7.0;
    r.other_ms = 1e-300;
    r.coverage_normal = t % 2 ? -1.0 : 1.0 - 1.0 / (t + 1.1);
    r.motion.field = {t, 0.1 * t};
    r.motion.routed = {1, 1.0 / 3.0};
    r.motion.skeleton = {t % 3, 0.25 * (t % 3)};
    r.motion.geodesic = {0, 0.0};
    r.motion.frontier = {t % 2, 0.7 * (t % 2)};
    r.motion.wait = {2, 0.0};
    r.motion.turn_s = 0.4 * t;
    r.motion.wait_s = 1.0 / 7.0;
    // Every part a distinct number, so that a swapped column shows.
    double v = 0.125 + t;
    for (const StepPartColumn& c : step_part_columns()) {
      r.parts.*c.member = v / 3.0;
      v += 1.0;
    }
    rows.push_back(r);
  }
  return rows;
}

std::string text(const std::vector<TimelineRow>& rows,
                 const std::string& provenance = "explore 0.1.0 seed=1") {
  std::ostringstream out;
  write_timeline(out, rows, provenance);
  return out.str();
}

Timeline parse(const std::string& s) {
  std::istringstream in(s);
  return read_timeline(in, "timeline.csv");
}

std::string error_of(const std::string& s) {
  try {
    parse(s);
  } catch (const Error& e) {
    EXPECT_EQ(e.file(), "timeline.csv");
    return e.what();
  }
  ADD_FAILURE() << "no error for:\n" << s;
  return "";
}

TEST(TimelineCsv, RoundTripIsExact) {
  const std::vector<TimelineRow> rows = sample();
  const Timeline back = parse(text(rows));
  EXPECT_EQ(back.provenance, "explore 0.1.0 seed=1");
  ASSERT_EQ(back.rows.size(), rows.size());
  for (std::size_t i = 0; i < rows.size(); ++i) {
    const TimelineRow &a = rows[i], &b = back.rows[i];
    EXPECT_EQ(a.step, b.step);
    EXPECT_EQ(a.time_s, b.time_s);
    EXPECT_EQ(a.coverage, b.coverage);
    EXPECT_EQ(a.entropy_bits, b.entropy_bits);
    EXPECT_EQ(a.travel_m, b.travel_m);
    EXPECT_EQ(a.degenerate_points, b.degenerate_points);
    EXPECT_EQ(a.wedges, b.wedges);
    EXPECT_EQ(a.trisectors, b.trisectors);
    EXPECT_EQ(a.field_ms, b.field_ms);
    EXPECT_EQ(a.path_ms, b.path_ms);
    EXPECT_EQ(a.trajectory_ms, b.trajectory_ms);
    EXPECT_EQ(a.other_ms, b.other_ms);
    EXPECT_EQ(a.coverage_normal, b.coverage_normal);
    for (MotionMode m :
         {MotionMode::kField, MotionMode::kRouted, MotionMode::kSkeleton,
          MotionMode::kGeodesic, MotionMode::kFrontier, MotionMode::kWait}) {
      EXPECT_EQ(a.motion[m].sub_steps, b.motion[m].sub_steps);
      if (m != MotionMode::kWait) {
        EXPECT_EQ(a.motion[m].metres, b.motion[m].metres);
      }
    }
    EXPECT_EQ(a.motion.turn_s, b.motion.turn_s);
    EXPECT_EQ(a.motion.wait_s, b.motion.wait_s);
    EXPECT_TRUE(b.parts_timed);
    for (const StepPartColumn& c : step_part_columns())
      EXPECT_EQ(a.parts.*c.member, b.parts.*c.member) << c.name;
  }
  // Header only is a valid, empty timeline.
  EXPECT_TRUE(parse(text({}, "")).rows.empty());
}

TEST(TimelineCsv, WrittenText) {
  std::vector<TimelineRow> rows(1);
  rows[0].time_s = 4;
  rows[0].coverage = 0.25;
  rows[0].degenerate_points = 5;
  rows[0].wedges = 3;
  rows[0].trisectors = 2;
  rows[0].field_ms = 1.5;
  rows[0].parts.key_ms = 0.75;
  rows[0].parts.output_ms = 2;
  const char* header =
      "step,time_s,coverage,entropy_bits,travel_m,degenerate_points,"
      "wedges,trisectors,field_ms,path_ms,trajectory_ms,other_ms,"
      "coverage_normal,field_sub,field_m,routed_sub,routed_m,"
      "skeleton_sub,skeleton_m,geodesic_sub,geodesic_m,frontier_sub,"
      "frontier_m,wait_sub,turn_s,wait_s,floor_ms,key_ms,topology_ms,"
      "contact_ms,gain_ms,routing_ms,frontier_ms,views_ms,motion_ms,"
      "volumes_ms,render_ms,octomap_ms,tsdf_ms,coverage_ms,output_ms";
  EXPECT_EQ(text(rows, "p"), std::string("# provenance: p\n") + header +
                                 "\n"
                                 "0,4,0.25,0,0,5,3,2,1.5,0,0,0,-1,0,0,0,0,0,0,"
                                 "0,0,0,0,0,0,0,0,0.75,0,0,0,0,0,0,0,0,0,0,0,"
                                 "0,2\n");
  EXPECT_EQ(std::string(timeline_header()), header);
}

// The planning and simulation sums (docs/formats.md "Run timelines").
TEST(TimelineCsv, PlanningAndSimulationSums) {
  TimelineRow r;
  r.field_ms = 10;
  r.path_ms = 20;
  r.trajectory_ms = 30;
  r.other_ms = 40;
  r.parts.volumes_ms = 5;
  r.parts.render_ms = 1;
  r.parts.octomap_ms = 2;
  r.parts.tsdf_ms = 3;
  r.parts.coverage_ms = 4;  // in neither sum
  r.parts.gain_ms = 7;      // inside path_ms already
  EXPECT_EQ(r.planning_ms(), 65.0);
  EXPECT_EQ(r.simulation_ms(), 6.0);
}

// Timelines written before the motion columns existed still read.
TEST(TimelineCsv, ReadsTheOlderTwelveColumnLayout) {
  const Timeline t = parse(
      "step,time_s,coverage,entropy_bits,travel_m,degenerate_points,"
      "wedges,trisectors,field_ms,path_ms,trajectory_ms,other_ms\n"
      "0,4,0.25,0,0,5,3,2,1.5,0,0,0\n");
  ASSERT_EQ(t.rows.size(), 1u);
  EXPECT_EQ(t.rows[0].coverage, 0.25);
  EXPECT_EQ(t.rows[0].coverage_normal, -1.0);
  EXPECT_EQ(t.rows[0].motion.sub_steps(), 0);
  EXPECT_FALSE(t.rows[0].parts_timed);
}

// ... and those written before the parts of the compute time.
TEST(TimelineCsv, ReadsTheOlderTwentySixColumnLayout) {
  const Timeline t = parse(
      "step,time_s,coverage,entropy_bits,travel_m,degenerate_points,"
      "wedges,trisectors,field_ms,path_ms,trajectory_ms,other_ms,"
      "coverage_normal,field_sub,field_m,routed_sub,routed_m,"
      "skeleton_sub,skeleton_m,geodesic_sub,geodesic_m,frontier_sub,"
      "frontier_m,wait_sub,turn_s,wait_s\n"
      "0,4,0.25,0,0,5,3,2,1.5,0,0,0,0.5,3,0.25,0,0,0,0,0,0,0,0,1,0,0\n");
  ASSERT_EQ(t.rows.size(), 1u);
  EXPECT_EQ(t.rows[0].coverage_normal, 0.5);
  EXPECT_EQ(t.rows[0].motion.field.sub_steps, 3);
  EXPECT_EQ(t.rows[0].motion.wait.sub_steps, 1);
  EXPECT_FALSE(t.rows[0].parts_timed);
  EXPECT_EQ(t.rows[0].parts.render_ms, 0.0);
  // The old header with a row of the current length is refused.
  EXPECT_NE(error_of("step,time_s,coverage,entropy_bits,travel_m,"
                     "degenerate_points,wedges,trisectors,field_ms,path_ms,"
                     "trajectory_ms,other_ms,coverage_normal,field_sub,"
                     "field_m,routed_sub,routed_m,skeleton_sub,skeleton_m,"
                     "geodesic_sub,geodesic_m,frontier_sub,frontier_m,"
                     "wait_sub,turn_s,wait_s\n"
                     "0,4,0.25,0,0,5,3,2,1.5,0,0,0,0.5,3,0.25,0,0,0,0,0,0,0,"
                     "0,1,0,0,0,0,0,0,0,0,0,0,0,0,0,0,0,0,0\n")
                .find("expected 26"),
            std::string::npos);
}

// A row of the current layout: its first 26 fields, then the 15 parts.
std::string row(const std::string& first,
                const std::string& parts = "0,0,0,0,0,0,0,0,0,0,0,0,0,0,0") {
  return first + "," + parts + "\n";
}

TEST(TimelineCsv, ReaderErrors) {
  const std::string good = text(sample());
  const std::string header = std::string(timeline_header()) + "\n";
  const std::string ok =
      "0,4,0.5,1,1,1,1,0,1,1,1,1,-1,0,0,0,0,0,0,0,0,0,0,0,0,0";
  auto error_in = [&](const std::string& rows, const std::string& what) {
    const std::string e = error_of(header + rows);
    EXPECT_NE(e.find(what), std::string::npos) << e;
  };
  EXPECT_NE(error_of("").find("no header"), std::string::npos);
  EXPECT_NE(
      error_of("time,coverage\n0,1\n").find("line 1: expected the header"),
      std::string::npos);
  error_in("0,4,0.5\n", "line 2: expected 41");
  error_in(ok + "\n", "line 2: expected 41");  // the parts missing
  EXPECT_EQ(parse(header + row(ok)).rows.size(), 1u);
  error_in(row("0,4,0.5,1,1,1,1,0,1,1,1,x,-1,0,0,0,0,0,0,0,0,0,0,0,0,0"),
           "other_ms");
  error_in(row("1,4,0.5,1,1,1,1,0,1,1,1,1,-1,0,0,0,0,0,0,0,0,0,0,0,0,0"),
           "step must be 0");
  error_in(row("0,4,1.5,1,1,1,1,0,1,1,1,1,-1,0,0,0,0,0,0,0,0,0,0,0,0,0"),
           "coverage");
  error_in(row("0,4,0.5,1,1,-1,1,0,1,1,1,1,-1,0,0,0,0,0,0,0,0,0,0,0,0,0"),
           "degenerate");
  error_in(row("0,4,0.5,1,1,1,1,0,-1,1,1,1,-1,0,0,0,0,0,0,0,0,0,0,0,0,0"),
           "compute");
  error_in(row("0,8,0.5,1,1,1,1,0,1,1,1,1,-1,0,0,0,0,0,0,0,0,0,0,0,0,0") +
               row("1,4,0.5,1,1,1,1,0,1,1,1,1,-1,0,0,0,0,0,0,0,0,0,0,0,0,0"),
           "line 3: time_s 4 is before");
  error_in("\n", "blank line");
  error_in(row("0,4,0.5,1,1,1,1,0,1,1,1,1,2,0,0,0,0,0,0,0,0,0,0,0,0,0"),
           "coverage_normal");
  error_in(row("0,4,0.5,1,1,1,1,0,1,1,1,1,-1,0,-1,0,0,0,0,0,0,0,0,0,0,0"),
           "motion");
  // A part: a non-number, negative.
  error_in(row(ok, "0,0,0,0,0,0,0,y,0,0,0,0,0,0,0"), "views_ms");
  error_in(row(ok, "0,0,0,0,0,0,0,0,0,0,-1,0,0,0,0"),
           "render_ms must be a finite time >= 0");
  // CRLF line ends are accepted.
  std::string crlf;
  for (char c : good) {
    if (c == '\n') crlf += '\r';
    crlf += c;
  }
  EXPECT_EQ(parse(crlf).rows.size(), sample().size());
}

TEST(TimelineCsv, WriterChecksAndIsAtomic) {
  std::vector<TimelineRow> rows = sample();
  rows[3].step = 7;
  std::ostringstream out;
  EXPECT_THROW(write_timeline(out, rows, ""), Error);
  rows = sample();
  rows[2].coverage = std::nan("");
  EXPECT_THROW(write_timeline(out, rows, ""), Error);

  testing::TempDir dir;
  const std::string path = dir.file("timeline.csv");
  write_timeline(path, sample(), "p");
  const std::string before = testing::read_file(path);
  EXPECT_EQ(read_timeline(path).rows.size(), sample().size());
  EXPECT_THROW(write_timeline(path, rows, "p"), Error);
  EXPECT_EQ(testing::read_file(path), before);  // untouched
  EXPECT_EQ(testing::list_dir(dir.path()),
            std::vector<std::string>{"timeline.csv"});
  EXPECT_THROW(read_timeline(dir.file("missing.csv")), Error);
}

}  // namespace
}  // namespace ts
