// field-interp: the K + 1 frames between two key frames, by the space-time
// interpolation of §4.1 eq. 4-5 (or the paper's point-wise linear baseline).
// Prints the JSON summary of the written sequence.
//
//   field-interp prev.tfield key.tfield [--sub-steps 10] [--solver dct]
//                [--interp spacetime] -o seq.tfield

#include <iostream>

#include "common/tool.h"
#include "core/error.h"
#include "field/space_time.h"

namespace {

struct Options {
  std::string prev;    // .tfield, the previous key frame T^{t-1}
  std::string key;     // .tfield, the current key frame T^t
  std::string output;  // .tfield, K + 1 frames
  std::string solver = "dct";
  std::string interp = "spacetime";
  // Set from the command line: which space-time-only options were given.
  std::string spacetime_only_given;
  ts::InterpOptions interpolation;

  void validate() {
    if (solver == "dct")
      interpolation.solver = ts::SpaceTimeSolver::kDct;
    else if (solver == "cholmod")
      interpolation.solver = ts::SpaceTimeSolver::kCholmod;
    else
      throw ts::Error("--solver",
                      "must be dct or cholmod, got '" + solver + "'");
    if (interp == "spacetime")
      interpolation.method = ts::InterpMethod::kSpaceTime;
    else if (interp == "linear")
      interpolation.method = ts::InterpMethod::kLinear;
    else
      throw ts::Error("--interp",
                      "must be spacetime or linear, got '" + interp + "'");
    // An option that would be silently ignored is a usage error.
    if (interpolation.method == ts::InterpMethod::kLinear &&
        !spacetime_only_given.empty())
      throw ts::Error(spacetime_only_given,
                      "only applies to --interp spacetime");
    interpolation.validate();
  }
};

}  // namespace

int main(int argc, char** argv) {
  ts::app::Tool tool(
      "field-interp",
      "Interpolate K sub-step tensor fields between the previous and the "
      "current key frame (paper §4.1 eq. 4-5: the space-time bi-harmonic "
      "energy with soft Dirichlet conditions at frames 0 and K, solved "
      "exactly by a spatial DCT; or point-wise linear interpolation). Writes "
      "one .tfield of K + 1 frames at times t_prev + k * time-step / K on the "
      "current key frame's grid and prints its JSON summary.");
  Options o;
  ts::InterpOptions& p = o.interpolation;
  CLI::App& cli = tool.cli();
  cli.option_defaults()->always_capture_default();
  cli.add_option("prev", o.prev,
                 "Previous key frame T^{t-1} (.tfield with one frame); "
                 "resampled onto the current key frame's grid if the map "
                 "grew (same resolution and lattice required)")
      ->required();
  cli.add_option("key", o.key, "Current key frame T^t (.tfield with one frame)")
      ->required();
  cli.add_option("-o,--output", o.output, "Output sequence .tfield")
      ->required();
  cli.add_option("--sub-steps", p.sub_steps,
                 "Paper's K: sub-steps per time step (K + 1 frames)");
  cli.add_option("--interp", o.interp,
                 "spacetime (eq. 4-5) or linear (point-wise, the paper's "
                 "baseline without temporal coherence)");
  CLI::Option* solver = cli.add_option(
      "--solver", o.solver,
      "spacetime solver: dct (exact, fast) or cholmod (sparse Cholesky "
      "reference, small grids)");
  CLI::Option* alpha = cli.add_option(
      "--alpha", p.alpha, "Paper's alpha: weight of the key-frame terms");
  CLI::Option* omega_s = cli.add_option(
      "--omega-s", p.omega_s, "Paper's omega_S: spatial Laplacian weight");
  CLI::Option* omega_t = cli.add_option(
      "--omega-t", p.omega_t, "Paper's omega_T: temporal Laplacian weight");
  cli.add_option("--time-step", p.time_step,
                 "Duration of one time step (s): frame k is at t_prev + k * "
                 "time-step / K");
  return tool.main(
      argc, argv,
      [&] {
        for (CLI::Option* opt : {solver, alpha, omega_s, omega_t})
          if (opt->count() > 0) o.spacetime_only_given = opt->get_name();
        o.validate();
      },
      [&] {
        std::cout << ts::interpolate_key_frame_files(o.prev, o.key, o.output,
                                                     o.interpolation,
                                                     tool.provenance())
                  << '\n';
      });
}
