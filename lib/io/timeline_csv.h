#pragma once
// timeline.csv: one row per planning time step of an explore run
// (docs/formats.md "Run timelines"). explore writes it, eval reads it for the
// curves over time (coverage, entropy, degenerate points) and the per-step
// compute times of the paper's Table 2.
//
// Layout: optional '#' comment lines (the first is "# provenance: ..."), then
// the header line
//   step,time_s,coverage,entropy_bits,travel_m,degenerate_points,wedges,
//   trisectors,field_ms,path_ms,trajectory_ms,other_ms,coverage_normal,
//   field_sub,field_m,routed_sub,routed_m,skeleton_sub,skeleton_m,
//   geodesic_sub,geodesic_m,frontier_sub,frontier_m,wait_sub,turn_s,wait_s,
//   floor_ms,key_ms,topology_ms,contact_ms,gain_ms,routing_ms,frontier_ms,
//   views_ms,motion_ms,volumes_ms,render_ms,octomap_ms,tsdf_ms,
//   coverage_ms,output_ms
// (one line), then one comma-separated row per time step, steps 0, 1, 2, ...
// in order, times non-decreasing. The reader also takes the older headers
// of the first 12 columns only (then coverage_normal = -1 and no motion)
// and of the first 26 (without the parts of the compute time: parts_timed
// false).

#include <istream>
#include <ostream>
#include <string>
#include <vector>

#include "core/plan_types.h"

namespace ts {

// The parts of a step's compute time, wall clock, ms. Disjoint: every
// millisecond counts in at most one part, and every part lies inside one
// of TimelineRow's field_ms, path_ms, trajectory_ms and other_ms (named
// below; contact_ms in field and path); what those hold beyond their parts
// (copies, JSON round trips of the graph, bookkeeping) is in no part.
struct StepParts {
  double floor_ms = 0.0;     // field: floor projection of the OctoMap
  double key_ms = 0.0;       // field: key frame, topological control and
                             // interpolation of the sequence
  double topology_ms = 0.0;  // field: topology of frame K (topo-extract)
  double contact_ms = 0.0;   // field, path: contact tests (distance
                             // transforms) and reachable spaces (flood fills)
                             // built by the loop
  double gain_ms = 0.0;      // path: info-gain on the graph's edges
  double routing_ms = 0.0;   // path: route-plan at every sub-step
  double frontier_ms = 0.0;  // path: frontier searches, the local
                             // exhaustion test and travel targets
  double views_ms = 0.0;     // path: the view net's point gains
  double motion_ms = 0.0;    // path: pathlines, travel paths, a baseline
                             // planner's path, and executing them
  double volumes_ms = 0.0;   // other: the entropy volumes of info-gain and
                             // traj-opt rebuilt from the new map
  double render_ms = 0.0;    // other: depth images of the scans
  double octomap_ms = 0.0;   // other: OctoMap insertion (and pruning)
  double tsdf_ms = 0.0;      // other: TSDF fusion
  double coverage_ms = 0.0;  // other: coverage of the ground truth
  double output_ms = 0.0;    // other: scan files and the step log
};

struct TimelineRow {
  int step = 0;               // planning time step t, counted from 0
  double time_s = 0.0;        // simulated robot time at the end of the step, s
  double coverage = 0.0;      // fraction of ground-truth surface voxels
                              // observed occupied (lib/eval/coverage.h), [0, 1]
  double entropy_bits = 0.0;  // total entropy of the map, bits
  double travel_m = 0.0;      // robot path length so far, metres
  int degenerate_points = 0;  // wedges + trisectors of the key-frame field
  int wedges = 0;
  int trisectors = 0;
  // Wall-clock compute time of the step's components, milliseconds: tensor
  // field (key frame, topological control, interpolation, topology), path
  // (routing and advection), camera trajectory optimisation, and the rest
  // (scan simulation, map and TSDF integration, metrics).
  double field_ms = 0.0;
  double path_ms = 0.0;
  double trajectory_ms = 0.0;
  double other_ms = 0.0;
  // Coverage with the normal-direction tolerance (lib/eval/coverage.h; a
  // looser figure beside the strict `coverage`), [0, 1]; -1: not measured.
  double coverage_normal = -1.0;
  // The step's executed sub-steps and metres by motion mode, and its
  // seconds of in-place turns and standing (core/plan_types.h).
  MotionTally motion;
  // Where the four compute times above went (false: a file of an older
  // layout, parts all 0).
  bool parts_timed = true;
  StepParts parts;

  // The planning time of the step (everything but simulating the sensor,
  // inserting and fusing the scans, measuring coverage and writing files):
  // field + path + trajectory + the entropy volumes, ms.
  double planning_ms() const {
    return field_ms + path_ms + trajectory_ms + parts.volumes_ms;
  }
  // Simulating the sensor, OctoMap insertion, TSDF fusion, ms.
  double simulation_ms() const {
    return parts.render_ms + parts.octomap_ms + parts.tsdf_ms;
  }
};

// A column of StepParts: its name in timeline.csv (with "_ms") and member.
struct StepPartColumn {
  const char* name;
  double StepParts::*member;
};
// The parts in the order of their columns.
const std::vector<StepPartColumn>& step_part_columns();

// The header line without its newline.
const char* timeline_header();

// Writes the provenance comment (when not empty), the header and the rows.
// Numbers are written in their shortest exact form (format_double), so a
// file reads back bit for bit. Throws ts::Error on a non-finite value, a
// negative count or steps not numbered 0, 1, 2, ...
void write_timeline(std::ostream& out, const std::vector<TimelineRow>& rows,
                    const std::string& provenance);
// Atomic (the whole file is replaced, so explore may rewrite it every step).
void write_timeline(const std::string& path,
                    const std::vector<TimelineRow>& rows,
                    const std::string& provenance);

struct Timeline {
  std::string provenance;  // from the "# provenance:" comment, or ""
  std::vector<TimelineRow> rows;
};

// Throws ts::Error(source, "line N: ...") on a missing or different header,
// a row with another number of fields, a non-number, a negative count or
// compute time, coverage outside [0, 1], steps out of order or decreasing
// times. An empty table (header only) is valid.
Timeline read_timeline(std::istream& in, const std::string& source);
Timeline read_timeline(const std::string& path);

}  // namespace ts
