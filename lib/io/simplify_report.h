#pragma once
// The report of topo-simplify (docs/formats.md "Topology simplification
// reports"): one JSON object tagged "format": "tensorscan-simplify-report",
// "version": 1, that lists every candidate operation of topological control
// (§4.3) that was considered, with the rule, its numbers, the edited region
// and whether it was done or refused and why, plus the degenerate-point
// counts of the key frame before and after. Positions in metres (floor
// frame), regions in field cells.

#include <Eigen/Core>
#include <cstddef>
#include <ostream>
#include <string>
#include <utility>
#include <vector>

namespace ts {

constexpr const char* kSimplifyReportFormatTag = "tensorscan-simplify-report";

// Degenerate points of one frame: all detected ones and the nodes of the
// routing graph (those in known free space).
struct SimplifyCounts {
  int points = 0;  // every detected point (free, occupied, unknown space)
  int wedges = 0, trisectors = 0, higher_order = 0;  // of `points`
  int nodes = 0;  // graph nodes (points in known free space)
};

// A degenerate point as a candidate names it: graph node id of its round,
// type name ("wedge", "trisector"), position (metres) and local feature
// size lfs (metres; -1 unknown).
struct SimplifyReportPoint {
  int id = -1;
  std::string type;
  Eigen::Vector2d position = Eigen::Vector2d::Zero();
  double lfs = -1.0;
};

struct SimplifyReportEntry {
  int round = 0;       // extraction round (0-based)
  std::string rule;    // "cancel", "corner", "dead_end", "trisector"
  bool done = false;   // "done" or "refused"
  std::string reason;  // why refused, or what was done
  std::vector<SimplifyReportPoint> points;  // the point(s) operated on
  // The rule's numbers in a fixed order (angles in degrees, lengths in
  // metres; the key says the unit, e.g. "d_skel_m").
  std::vector<std::pair<std::string, double>> numbers;
  bool has_target = false;  // moves: the target position (metres)
  Eigen::Vector2d target = Eigen::Vector2d::Zero();
  bool has_landed = false;  // moves done: where the point is now (metres)
  Eigen::Vector2d landed = Eigen::Vector2d::Zero();
  // The region of the last edit tried: bounding box [i0, i1) x [j0, j1) in
  // field cells, the number of cells changed, and the regions tried
  // (iterations of the growth). iterations = 0: no edit was tried.
  int i0 = 0, j0 = 0, i1 = 0, j1 = 0;
  std::size_t region_cells = 0;
  int iterations = 0;
};

struct SimplifyReport {
  std::string input, map, gain, output;  // as given (gain may be empty)
  std::string provenance;                // tool and options
  // One line per rule: ("cancel", "on"), ("dead_end", "off: no --gain"),...
  std::vector<std::pair<std::string, std::string>> rules;
  // Parameters (units in the key), e.g. ("robot_radius_m", 0.28).
  std::vector<std::pair<std::string, double>> parameters;
  SimplifyCounts before, after;
  int rounds = 0;  // extraction rounds run
  std::vector<SimplifyReportEntry> operations;

  int done_count(const std::string& rule) const;
  int refused_count(const std::string& rule) const;
};

// Writes the report as one JSON object, keys in a fixed order, one
// top-level key per line and one operation per line (numbers in shortest
// round-trip form), so equal reports give equal bytes. Throws
// ts::Error("", ...) for a non-finite number.
void write_simplify_report(std::ostream& out, const SimplifyReport& report);
// Atomic write to `path` (temporary file + rename).
void write_simplify_report(const std::string& path,
                           const SimplifyReport& report);

// The JSON summary topo-simplify prints on stdout: output path, counts
// before and after, done / refused per rule, and the report path.
std::string simplify_summary(const SimplifyReport& report,
                             const std::string& report_path);

}  // namespace ts
