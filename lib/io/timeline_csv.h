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
//   geodesic_sub,geodesic_m,frontier_sub,frontier_m,wait_sub,turn_s,wait_s
// (one line), then one comma-separated row per time step, steps 0, 1, 2, ...
// in order, times non-decreasing. The reader also takes the older header
// of the first 12 columns only (then coverage_normal = -1 and no motion).

#include <istream>
#include <ostream>
#include <string>
#include <vector>

#include "core/plan_types.h"

namespace ts {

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
};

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
