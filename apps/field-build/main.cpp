// field-build: the key-frame tensor field of a floor map (§4.1 of the paper,
// design.md §5): boundary constraints by farthest-point sampling, tangents
// from the local boundary geometry, Gaussian blend (eq. 3) stored normalised
// by the total weight (lib/field/key_frame.h). Writes a
// one-frame .tfield (and optionally the constraints as CSV) and prints its
// JSON summary. --kind potential|gradient builds the vector fields of the
// paper's comparison instead (lib/field/vector_fields.h) as a .vfield.
//
//   field-build floor.yaml -o key.tfield [--constraints c.csv]
//   field-build floor.yaml --kind potential|gradient -o pf.vfield

#include <iostream>

#include "common/stage_options.h"
#include "common/tool.h"
#include "core/error.h"
#include "field/key_frame.h"
#include "field/vector_fields.h"

namespace {

struct Options {
  std::string input;        // floor map .yaml (map_server)
  std::string output;       // .tfield
  std::string constraints;  // .csv; empty: not written
  std::string kind = "tensor";
  ts::KeyFrameOptions key;

  void validate() const {
    key.validate();
    ts::FieldKind k;
    if (!ts::parse_field_kind(kind, &k))
      throw ts::Error(
          "--kind",
          "expected tensor, potential or gradient, got '" + kind + "'");
    if (k != ts::FieldKind::kTensor && !constraints.empty())
      throw ts::Error("--constraints", "only with --kind tensor");
  }
};

}  // namespace

int main(int argc, char** argv) {
  ts::app::Tool tool(
      "field-build",
      "Build the key-frame tensor field of a floor map (paper §4.1): occupied "
      "cells sharing an edge with free cells are the boundary; farthest-point "
      "samples of their centres at d_s are the constraints, each with the "
      "boundary tangent fitted around it; the field is the Gaussian blend of "
      "their basis tensors (eq. 3), stored divided by the total weight so "
      "that it stays defined far from every wall (|T| in [0, 1]). "
      "Writes a one-frame .tfield and prints its JSON summary. --kind "
      "potential writes the potential field of the same constraints' wall "
      "normals (Fig. 2a) and --kind gradient the gradient of the harmonic "
      "potential (1 on obstacles, 0 on unknown cells) as a .vfield.");
  Options o;
  CLI::App& cli = tool.cli();
  cli.option_defaults()->always_capture_default();
  cli.add_option("input", o.input, "Floor map .yaml (ROS map_server)")
      ->required();
  cli.add_option("-o,--output", o.output, "Key-frame tensor field (.tfield)")
      ->required();
  cli.add_option("--constraints", o.constraints,
                 "Also write the constraints (x,y,theta per line) to this "
                 ".csv");
  cli.add_option("--kind", o.kind,
                 "tensor (the key frame, .tfield), potential (blend of the "
                 "wall normals, .vfield) or gradient (-grad of the harmonic "
                 "potential, .vfield)");
  ts::app::add_key_frame_options(cli, o.key);
  cli.add_option("--time", o.key.time, "Time of the key frame (s)");
  return tool.main(
      argc, argv, [&] { o.validate(); },
      [&] {
        ts::FieldKind kind;
        ts::parse_field_kind(o.kind, &kind);
        // The default kind stays out of the provenance: a tensor field is
        // byte for byte what field-build wrote before --kind existed.
        std::string provenance = tool.provenance();
        const std::string tag = " kind=\"tensor\"";
        if (const auto at = provenance.find(tag); at != std::string::npos)
          provenance.erase(at, tag.size());
        if (kind == ts::FieldKind::kTensor)
          std::cout << ts::build_key_frame_file(
                           o.input, o.output, o.constraints, o.key, provenance)
                    << '\n';
        else
          std::cout << ts::build_vector_field_file(o.input, o.output, kind,
                                                   o.key, tool.provenance())
                    << '\n';
      });
}
