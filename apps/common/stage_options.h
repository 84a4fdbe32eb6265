#pragma once
// One registration per stage options struct (issue 14 item 8, as COLMAP's
// option manager): the stage tool and explore add a stage's flags through
// the same function, so that a flag's name, default and help text are the
// same wherever it appears, and explore's --print-config lines for those
// flags are valid options of the stage tool.
//
// Each function adds the flags to `cli` bound to the struct's fields (the
// struct's current values are the defaults shown). Flags a tool adds
// itself (inputs, outputs, --time) are not included.

#include <CLI/CLI.hpp>

#include "field/key_frame.h"
#include "topo/topo_graph.h"
#include "topo/topo_simplify.h"

namespace ts::app {

// field-build: --resolution, --ds, --sigma, --margin, --tangent-radius,
// --cutoff, --min-coherence, --corner-own-wall, --snap-tolerance,
// --snap-min-length.
void add_key_frame_options(CLI::App& cli, KeyFrameOptions& key);

// Degenerate-point detection (topo-extract, topo-simplify, path-advect):
// --zero-tolerance, --merge-radius.
void add_detection_options(CLI::App& cli, DetectionOptions& detection);

// topo-extract, besides detection: --step, --capture-radius, --max-length,
// --polyline-spacing, --duplicate-tolerance, --no-repair.
void add_topology_options(CLI::App& cli, TopologyOptions& topology);

// topo-simplify's rules and edits (detection not included): --no-cancel,
// --no-corner, --no-trisector, --corner-angle, --corner-margin,
// --corner-clearance, --gain-threshold, --gain-radius, --dead-end-keep,
// --trisector-reach, --trisector-attempts, --max-move, --max-rounds,
// --initial-margin, --margin-step, --max-iterations, --landing-tolerance,
// --warp-front, --warp-side.
void add_simplify_options(CLI::App& cli, SimplifyOptions& simplify);

}  // namespace ts::app
