#include "common/stage_options.h"

namespace ts::app {

void add_key_frame_options(CLI::App& cli, KeyFrameOptions& key) {
  cli.add_option("--resolution", key.resolution,
                 "Field cell size (m); 0: the map's resolution");
  cli.add_option("--ds", key.ds,
                 "Paper's sampling distance d_s of the farthest-point "
                 "sampling of the boundary (m)");
  cli.add_option("--sigma", key.sigma,
                 "Paper's Gaussian band width sigma of eq. 3 (m); 0: 2.5 d_s");
  cli.add_option("--margin", key.margin,
                 "Field grid margin around the map on every side (m, rounded "
                 "up to whole cells)");
  cli.add_option("--tangent-radius", key.tangent_radius,
                 "Radius of the boundary neighbourhood the tangent is fitted "
                 "to (m); 0: 2 d_s");
  cli.add_option("--cutoff", key.cutoff,
                 "Skip terms whose squared distance exceeds the nearest "
                 "constraint's by more than this many sigma^2");
  cli.add_option("--min-coherence", key.min_coherence,
                 "A boundary sample becomes a constraint only if its tangent "
                 "fit has at least this coherence (lambda1 - lambda2) / "
                 "(lambda1 + lambda2) in [0, 1] (isolated specks have 0)");
  cli.add_flag("--corner-own-wall", key.corner_own_wall,
               "At a corner, give each boundary sample the tangent of its own "
               "wall instead of the local fit that turns through the corner "
               "(the default keeps the field generic at corners)");
  cli.add_option("--snap-tolerance", key.snap_tolerance_deg,
                 "Give line tangents within this many degrees (mod 90) of a "
                 "dominant wall orientation of the map exactly that "
                 "orientation, so perpendicular walls get exactly "
                 "perpendicular tangents and the field turns with the room "
                 "(degrees at a tangent radius of 8 cells or more, widened as "
                 "8 / radius on coarser maps, at most 10; 0: no snap)");
  cli.add_option("--snap-min-length", key.snap_min_length,
                 "Wall length (m) of line samples a dominant orientation "
                 "needs at least");
}

void add_detection_options(CLI::App& cli, DetectionOptions& detection) {
  cli.add_option("--zero-tolerance", detection.zero_tolerance,
                 "Values below this fraction of the frame's largest |T| are "
                 "exact zeros (then decided by the symbolic perturbation)");
  cli.add_option("--merge-radius", detection.merge_radius,
                 "Same-type degenerate points closer than this (cells) merge "
                 "into one higher-order point; 0: never");
}

void add_topology_options(CLI::App& cli, TopologyOptions& topology) {
  cli.add_option("--step", topology.trace.step,
                 "RK4 step of separatrix tracing (cells)");
  cli.add_option("--capture-radius", topology.trace.capture_radius,
                 "A separatrix ends at a degenerate point it comes this close "
                 "to (cells)");
  cli.add_option("--max-length", topology.trace.max_length,
                 "Longest separatrix (m); 0: twice the grid's width + height");
  cli.add_option("--polyline-spacing", topology.trace.polyline_spacing,
                 "Arc length between the polyline points kept (cells)");
  cli.add_option("--duplicate-tolerance", topology.duplicate_tolerance,
                 "Traces between the same two points within this Hausdorff "
                 "distance (cells) are one separatrix");
  cli.add_flag("!--no-repair", topology.repair,
               "Do not join graph components by free-space shortest paths "
               "(§6 repair)");
}

void add_simplify_options(CLI::App& cli, SimplifyOptions& simplify) {
  cli.add_flag("!--no-cancel", simplify.cancel, "Do not cancel pairs (rule d)");
  cli.add_flag("!--no-corner", simplify.corner,
               "Do not move corner wedges (rule a)");
  cli.add_flag("!--no-trisector", simplify.trisector,
               "Do not move trisectors away from obstacles (rule c)");
  cli.add_option("--corner-angle", simplify.corner_angle,
                 "A wedge whose two separatrices meet at less than this "
                 "(degrees) sits in a sharp corner (paper: 90)");
  cli.add_option("--corner-margin", simplify.corner_margin,
                 "The walls at the corner's apex must also meet at less than "
                 "--corner-angle minus this (degrees), so rasterised right "
                 "angles never count as sharp");
  cli.add_option("--corner-clearance", simplify.corner_clearance,
                 "A corner wedge stops this far (cells) from the nearest "
                 "occupied cell centre");
  cli.add_option("--gain-threshold", simplify.gain_threshold,
                 "Gain below which no information is left (the paper's "
                 "termination threshold)");
  cli.add_option("--gain-radius", simplify.gain_radius,
                 "Gain samples within this distance (m) of a dead-end wedge "
                 "count as its surroundings");
  cli.add_option("--dead-end-keep", simplify.dead_end_keep,
                 "A dead-end wedge stops this far (cells of arc) short of "
                 "its neighbour");
  cli.add_option("--trisector-reach", simplify.trisector_reach,
                 "Arc length (m) of a trisector's separatrices that must be "
                 "collision-free (the paper's docking distance 0.5 m)");
  cli.add_option("--trisector-attempts", simplify.trisector_attempts,
                 "Target positions tried per trisector at most");
  cli.add_option("--max-move", simplify.max_move,
                 "Longest move of a degenerate point (m)");
  cli.add_option("--max-rounds", simplify.max_rounds,
                 "Rounds of graph extraction and edits at most");
  cli.add_option("--initial-margin", simplify.edit.initial_margin,
                 "Margin (cells) of the first edit region around the points");
  cli.add_option("--margin-step", simplify.edit.margin_step,
                 "Cells added to the region's margin per retry");
  cli.add_option("--max-iterations", simplify.edit.max_iterations,
                 "Regions tried per edit at most (growing the region)");
  cli.add_option("--landing-tolerance", simplify.edit.landing_tolerance,
                 "A moved point must land this close (cells) to its target");
  cli.add_option("--warp-front", simplify.edit.warp_front,
                 "Ramp (cells) of the move warp ahead of the target");
  cli.add_option("--warp-side", simplify.edit.warp_side,
                 "Smallest ramp (cells) of the move warp across the move");
}

}  // namespace ts::app
