// field-interp: the K + 1 frames between two key frames, by the space-time
// interpolation of §4.1 eq. 4-5 (or the paper's point-wise linear baseline).
// Prints the JSON summary of the written sequence.
//
//   field-interp prev.tfield key.tfield [--sub-steps 10] [--solver dct]
//                [--interp spacetime] -o seq.tfield

#include <iostream>

#include "common/stage_options.h"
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
  ts::app::StageFlags solve_flags;  // --solver, --alpha, --omega-s, --omega-t
  ts::InterpOptions interpolation;

  void validate() {
    ts::app::apply_interp_words(interp, solver, solve_flags, interpolation);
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
  o.solve_flags =
      ts::app::add_interp_options(cli, p, o.solver, ts::app::Spelling::kStage);
  cli.add_option("--time-step", p.time_step,
                 "Duration of one time step (s): frame k is at t_prev + k * "
                 "time-step / K");
  return tool.main(
      argc, argv, [&] { o.validate(); },
      [&] {
        std::cout << ts::interpolate_key_frame_files(o.prev, o.key, o.output,
                                                     o.interpolation,
                                                     tool.provenance())
                  << '\n';
      });
}
