// render: draws artifacts into a PNG. The first file is the base layer and
// defines the picture (a floor map .yaml, a tensor field .tfield or a vector
// field .vfield, drawn as its line field; north =
// +y up); later files are drawn over it (tensor fields, topology graphs;
// later issues add paths). Prints a JSON summary of the picture.
//
//   render floor.yaml -o picture.png [--scale N]
//   render key.tfield [--map floor.yaml] [--frame N] -o field.png
//   render key.tfield topo.json --map floor.yaml -o topo.png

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
    if (render.frame < 0) throw ts::Error("--frame", "must be >= 0");
  }
};

}  // namespace

int main(int argc, char** argv) {
  ts::app::Tool tool("render",
                     "Draw artifacts into a PNG: a floor map (free white, "
                     "occupied black, unknown grey, north up) and tensor "
                     "fields (line integral convolution of the major "
                     "eigenvectors, tinted by anisotropy: red near degenerate "
                     "points, blue where strongly anisotropic) and topology "
                     "graphs (topo.json: wedges as green discs, trisectors as "
                     "magenta triangles, separatrices orange, open edges "
                     "blue and repaired ones purple, both dashed). The first "
                     "file is the base layer and defines the picture.");
  Options o;
  CLI::App& cli = tool.cli();
  cli.option_defaults()->always_capture_default();
  cli.add_option("inputs", o.inputs,
                 "Files to draw, base layer first (a floor map .yaml or a "
                 ".tfield; later: .tfield or topo.json layers over it)")
      ->required();
  cli.add_option("-o,--output", o.output, "Picture (.png)")->required();
  cli.add_option("--scale", o.render.scale,
                 "Pixels per map cell; 0: the smallest scale that makes the "
                 "long side at least 512 pixels");
  cli.add_option("--frame", o.render.frame,
                 "Frame of the tensor field(s) to draw (0-based)");
  cli.add_option("--map", o.render.map,
                 "Floor map .yaml drawn under a tensor-field base layer");
  return tool.main(
      argc, argv, [&] { o.validate(); },
      [&] {
        std::cout << ts::render_to_png(o.inputs, o.output, o.render) << '\n';
      });
}
