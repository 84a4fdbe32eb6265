// render: draws artifacts into a PNG. The first file is the base layer and
// defines the picture (today: a floor map .yaml; north = +y up); later
// issues add layers (field, topology, path) as more FILE arguments.
// Prints a JSON summary of the picture.
//
//   render floor.yaml -o picture.png [--scale N]

#include <iostream>
#include <vector>

#include "common/tool.h"
#include "core/error.h"
#include "map/render_map.h"

namespace {

struct Options {
  std::vector<std::string> inputs;
  std::string output;
  ts::RenderOptions render;
  void validate() const {
    if (render.scale < 0)
      throw ts::Error("--scale", "must be >= 0 (0: automatic)");
  }
};

}  // namespace

int main(int argc, char** argv) {
  ts::app::Tool tool("render",
                     "Draw artifacts into a PNG: a floor map (free white, "
                     "occupied black, unknown grey, north up) as the base "
                     "layer.");
  Options o;
  CLI::App& cli = tool.cli();
  cli.option_defaults()->always_capture_default();
  cli.add_option("inputs", o.inputs,
                 "Files to draw, base layer first (a floor map .yaml)")
      ->required();
  cli.add_option("-o,--output", o.output, "Picture (.png)")->required();
  cli.add_option("--scale", o.render.scale,
                 "Pixels per map cell; 0: the smallest scale that makes the "
                 "long side at least 512 pixels");
  return tool.main(
      argc, argv, [&] { o.validate(); },
      [&] {
        std::cout << ts::render_to_png(o.inputs, o.output, o.render) << '\n';
      });
}
