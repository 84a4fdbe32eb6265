#include "io/floor_map.h"

#include <array>
#include <cctype>
#include <cmath>
#include <cstring>
#include <iterator>
#include <map>
#include <opencv2/core.hpp>
#include <opencv2/imgcodecs.hpp>
#include <sstream>

#include "core/atomic_file.h"
#include "core/error.h"
#include "core/log.h"
#include "core/parse.h"
#include "io/image_guard.h"
#include "io/open_input.h"

namespace ts {

namespace {

// ---------------------------------------------------------------- YAML ----

struct YamlValue {
  std::string text;  // comment stripped, trimmed, quotes kept
  int line = 0;
};

// Cuts a trailing YAML comment: '#' at the start or after a blank, outside
// quotes ("a#b" keeps its '#', "a #b" does not).
std::string strip_comment(const std::string& text) {
  char quote = 0;
  for (std::size_t k = 0; k < text.size(); ++k) {
    const char c = text[k];
    if (quote) {
      if (c == quote) quote = 0;
    } else if (c == '"' || c == '\'') {
      quote = c;
    } else if (c == '#' &&
               (k == 0 || text[k - 1] == ' ' || text[k - 1] == '\t')) {
      return text.substr(0, k);
    }
  }
  return text;
}

// Removes one pair of matching surrounding quotes.
std::string unquote(const std::string& text) {
  if (text.size() >= 2 && (text.front() == '"' || text.front() == '\'') &&
      text.back() == text.front())
    return text.substr(1, text.size() - 2);
  return text;
}

std::string where(const std::string& key, int line) {
  return "key '" + key + "' (line " + std::to_string(line) + ")";
}

const YamlValue& required(const std::map<std::string, YamlValue>& keys,
                          const std::string& key, const std::string& source) {
  const auto it = keys.find(key);
  if (it == keys.end())
    throw Error(source, "map YAML lacks the required key '" + key + "'");
  if (it->second.text.empty())
    throw Error(source, where(key, it->second.line) + " has no value");
  return it->second;
}

double threshold(const std::map<std::string, YamlValue>& keys,
                 const std::string& key, const std::string& source) {
  const YamlValue& v = required(keys, key, source);
  const double t = parse_double(v.text, source, where(key, v.line));
  if (t < 0.0 || t > 1.0)
    throw Error(source,
                where(key, v.line) + " must be in [0, 1], got " + v.text);
  return t;
}

void check_meta(const MapYaml& meta, const std::string& source) {
  if (!(meta.resolution > 0.0) || !std::isfinite(meta.resolution))
    throw Error(source, "map resolution must be a positive number of metres");
  if (!(meta.free_thresh >= 0.0 && meta.free_thresh <= 1.0) ||
      !(meta.occupied_thresh >= 0.0 && meta.occupied_thresh <= 1.0))
    throw Error(source, "map thresholds must be in [0, 1]");
  if (!(meta.free_thresh < meta.occupied_thresh))
    throw Error(source, "free_thresh (" + format_double(meta.free_thresh) +
                            ") must be below occupied_thresh (" +
                            format_double(meta.occupied_thresh) + ")");
}

// --------------------------------------------------------------- images ----

std::uint32_t crc32(const std::uint8_t* data, std::size_t n) {
  // The CRC-32 of PNG chunks (ISO 3309, reflected polynomial 0xEDB88320).
  static const auto table = [] {
    std::array<std::uint32_t, 256> t{};
    for (std::uint32_t k = 0; k < 256; ++k) {
      std::uint32_t c = k;
      for (int b = 0; b < 8; ++b)
        c = (c & 1u) ? 0xEDB88320u ^ (c >> 1) : c >> 1;
      t[k] = c;
    }
    return t;
  }();
  std::uint32_t c = 0xFFFFFFFFu;
  for (std::size_t k = 0; k < n; ++k)
    c = table[(c ^ data[k]) & 0xffu] ^ (c >> 8);
  return c ^ 0xFFFFFFFFu;
}

// Structural check of a PNG before it reaches libpng: the chunks must lie
// inside the buffer with correct CRCs, IHDR first and IEND present, and the
// samples must be 8-bit. (libpng would also fail on most of these, but it
// prints its own complaint to stderr; this gives one clear ts::Error.)
void check_png(const std::vector<std::uint8_t>& b, const std::string& source) {
  std::size_t pos = 8;
  bool first = true;
  while (true) {
    if (pos + 12 > b.size())
      throw Error(source, "PNG is truncated: it ends at byte " +
                              std::to_string(b.size()) +
                              " before its IEND chunk");
    const std::uint32_t length = read_be32(&b[pos]);
    const std::string type(reinterpret_cast<const char*>(&b[pos + 4]), 4);
    if (length > 0x7fffffffu || pos + 12 + length > b.size())
      throw Error(source, "PNG is truncated: chunk '" + type + "' at byte " +
                              std::to_string(pos) + " runs past the end (" +
                              std::to_string(b.size()) + " bytes)");
    if (crc32(&b[pos + 4], 4 + length) != read_be32(&b[pos + 8 + length]))
      throw Error(source, "PNG is corrupt: CRC mismatch in chunk '" + type +
                              "' at byte " + std::to_string(pos));
    if (first) {
      if (type != "IHDR" || length != 13)
        throw Error(source, "PNG is corrupt: the first chunk is not IHDR");
      const std::uint32_t w = read_be32(&b[pos + 8]), h = read_be32(&b[pos + 12]);
      if (w == 0 || h == 0)
        throw Error(source, "PNG has an implausible size " + std::to_string(w) +
                                "x" + std::to_string(h));
      if (b[pos + 16] == 16)
        throw Error(source,
                    "PNG has 16-bit samples; map images must be 8-bit, as "
                    "map_server reads them (is this a depth image?)");
      first = false;
    }
    if (type == "IEND") return;
    pos += 12 + length;
  }
}

// Binary PGM: the header's size and maxval must agree with the data.
void check_pgm(const std::vector<std::uint8_t>& b, const std::string& source) {
  std::size_t pos = 2;
  std::string w_text, h_text, max_text;
  if (!pnm_token(b, pos, w_text) || !pnm_token(b, pos, h_text) ||
      !pnm_token(b, pos, max_text) || pos >= b.size() || !std::isspace(b[pos]))
    throw Error(source,
                "PGM header is corrupt (expected 'P5 <width> "
                "<height> <maxval>')");
  ++pos;  // the single blank before the raster
  const long w = parse_int(w_text, source, "PGM width");
  const long h = parse_int(h_text, source, "PGM height");
  const long maxval = parse_int(max_text, source, "PGM maxval");
  if (w <= 0 || h <= 0 || w > 1000000 || h > 1000000)
    throw Error(source, "PGM has an implausible size " + w_text + "x" + h_text);
  if (maxval <= 0 || maxval > 255)
    throw Error(source, "PGM maxval is " + max_text +
                            "; map images must be 8-bit (maxval <= 255), as "
                            "map_server reads them");
  const std::size_t expected =
      static_cast<std::size_t>(w) * static_cast<std::size_t>(h);
  if (b.size() - pos < expected)
    throw Error(source, "PGM data is truncated: the header says " + w_text +
                            "x" + h_text + " (" + std::to_string(expected) +
                            " pixel bytes), found " +
                            std::to_string(b.size() - pos));
}

// Channel values of one pixel as SDL_image hands them to map_server:
// gray -> 1 byte; gray+alpha -> R=G=B=gray plus alpha; colour -> R, G, B
// [, A] in that order. OpenCV delivers B, G, R [, A].
struct SdlPixel {
  int color_sum = 0;    // sum of the colour bytes
  int color_count = 1;  // number of colour bytes
  int alpha = 1;        // the byte map_server calls "alpha" (see below)
  bool has_alpha = false;
};

}  // namespace

// ------------------------------------------------------------ reading ----

MapYaml read_map_yaml(std::istream& in, const std::string& source) {
  std::map<std::string, YamlValue> keys;
  MapYaml meta;
  std::string line;
  int line_no = 0;
  while (std::getline(in, line)) {
    ++line_no;
    if (!line.empty() && line.back() == '\r') line.pop_back();
    const std::string t = trim(line);
    if (t.empty() || t == "---" || t == "...") continue;
    if (t[0] == '#') {
      // Our writers record provenance as a comment map_server ignores.
      const std::string body = trim(t.substr(1));
      if (body.compare(0, 11, "provenance:") == 0)
        meta.provenance = trim(body.substr(11));
      continue;
    }
    if (line[0] == ' ' || line[0] == '\t')
      throw Error(source, "line " + std::to_string(line_no) +
                              ": indented YAML is not supported (a "
                              "map_server map is flat 'key: value' lines)");
    const std::size_t colon = line.find(':');
    if (colon == std::string::npos || colon == 0 ||
        (colon + 1 < line.size() && line[colon + 1] != ' ' &&
         line[colon + 1] != '\t'))
      throw Error(source, "line " + std::to_string(line_no) +
                              ": expected 'key: value', got '" +
                              t.substr(0, 60) + "'");
    const std::string key = trim(line.substr(0, colon));
    if (keys.count(key))
      throw Error(source, "line " + std::to_string(line_no) + ": key '" + key +
                              "' appears twice");
    keys[key] = {trim(strip_comment(line.substr(colon + 1))), line_no};
  }
  if (in.bad()) throw Error(source, "read error");

  meta.image = unquote(required(keys, "image", source).text);
  if (meta.image.empty())
    throw Error(source, where("image", keys["image"].line) + " is empty");

  const YamlValue& res = required(keys, "resolution", source);
  meta.resolution =
      parse_double(res.text, source, where("resolution", res.line));
  if (!(meta.resolution > 0.0))
    throw Error(source, where("resolution", res.line) +
                            " must be positive, got " + res.text);

  const YamlValue& org = required(keys, "origin", source);
  const std::string& o = org.text;
  if (o.size() < 2 || o.front() != '[' || o.back() != ']')
    throw Error(source, where("origin", org.line) +
                            " must be a list [x, y, yaw], got '" + o + "'");
  const std::vector<double> origin = parse_double_list(
      o.substr(1, o.size() - 2), source, where("origin", org.line), 3);
  meta.origin_x = origin[0];
  meta.origin_y = origin[1];
  meta.origin_yaw = origin[2];

  // map_server reads negate as an integer (non-zero = negate); YAML
  // booleans are accepted too.
  const YamlValue& neg = required(keys, "negate", source);
  const std::string n = unquote(neg.text);
  if (n == "true" || n == "True" || n == "false" || n == "False")
    meta.negate = n[0] == 't' || n[0] == 'T';
  else
    meta.negate = parse_int(n, source, where("negate", neg.line)) != 0;

  meta.occupied_thresh = threshold(keys, "occupied_thresh", source);
  meta.free_thresh = threshold(keys, "free_thresh", source);
  check_meta(meta, source);

  const auto mode = keys.find("mode");
  if (mode != keys.end()) {
    const std::string m = unquote(mode->second.text);
    if (m == "trinary")
      meta.mode = MapMode::kTrinary;
    else if (m == "scale")
      meta.mode = MapMode::kScale;
    else if (m == "raw")
      meta.mode = MapMode::kRaw;
    else
      throw Error(source, where("mode", mode->second.line) +
                              " must be trinary, scale or raw, got '" + m +
                              "'");
  }
  return meta;
}

Grid2D<std::int8_t> decode_map_image(const std::vector<std::uint8_t>& bytes,
                                     const MapYaml& meta,
                                     const std::string& source) {
  check_meta(meta, source);
  static const std::uint8_t kPngMagic[8] = {0x89, 'P',  'N',  'G',
                                            '\r', '\n', 0x1a, '\n'};
  if (bytes.size() >= 8 && std::memcmp(bytes.data(), kPngMagic, 8) == 0)
    check_png(bytes, source);
  else if (bytes.size() >= 2 && bytes[0] == 'P' && bytes[1] == '5')
    check_pgm(bytes, source);
  // Size and data length of any container before OpenCV allocates the
  // decoded image (io/image_guard.h); containers the guard cannot size are
  // not handed to OpenCV at all.
  if (sniff_image(bytes) == ImageContainer::kOther)
    throw Error(source, "cannot decode the map image (" +
                            std::to_string(bytes.size()) +
                            " bytes; expected a PNG, PGM/PPM/PBM, BMP, TIFF "
                            "or JPEG)");
  guard_image_bytes(bytes, source);

  cv::Mat img;
  try {
    img = cv::imdecode(bytes, cv::IMREAD_UNCHANGED);
  } catch (const cv::Exception& e) {
    throw Error(source,
                std::string("cannot decode the map image: ") + e.what());
  }
  if (img.empty())
    throw Error(source, "cannot decode the map image (" +
                            std::to_string(bytes.size()) +
                            " bytes; expected a PGM, PNG or other image "
                            "OpenCV reads)");
  if (img.depth() != CV_8U)
    throw Error(source, "map image has " +
                            std::string(img.depth() == CV_16U ? "16-bit"
                                                              : "non-8-bit") +
                            " samples; map_server reads 8-bit images only");
  const int channels = img.channels();
  if (channels < 1 || channels > 4)
    throw Error(source, "map image has " + std::to_string(channels) +
                            " channels (expected 1 to 4)");
  if (img.cols <= 0 || img.rows <= 0)
    throw Error(source, "map image has an implausible size");

  GridGeometry grid;
  grid.width = img.cols;
  grid.height = img.rows;
  grid.resolution = meta.resolution;
  grid.origin = Eigen::Vector2d(meta.origin_x, meta.origin_y);
  Grid2D<std::int8_t> cells(grid, kCellUnknown);

  const bool trinary = meta.mode == MapMode::kTrinary;
  for (int r = 0; r < img.rows; ++r) {
    const std::uint8_t* row = img.ptr<std::uint8_t>(r);
    for (int c = 0; c < img.cols; ++c) {
      const std::uint8_t* p = row + static_cast<std::size_t>(c) * channels;
      SdlPixel px;
      switch (channels) {
        case 1:  // map_server: one byte per pixel, "alpha" = 1 (opaque)
          px = {p[0], 1, 1, false};
          break;
        case 2:  // gray + alpha: SDL expands the gray to R = G = B
          px = {3 * p[0], 3, p[1], true};
          break;
        case 3:  // no alpha mask: map_server still takes the last byte of
                 // the pixel (blue, in SDL's R,G,B order) as "alpha"
          px = {p[0] + p[1] + p[2], 3, p[0], false};
          break;
        default:  // B, G, R, A
          px = {p[0] + p[1] + p[2], 3, p[3], true};
          break;
      }
      // In trinary mode map_server averages the alpha byte in with the
      // colours (kept for compatibility in ROS 1); otherwise alpha is
      // excluded from the mean.
      int sum = px.color_sum;
      int count = px.color_count;
      if (px.has_alpha && trinary) {
        sum += px.alpha;
        ++count;
      }
      double avg = sum / static_cast<double>(count);
      if (meta.negate) avg = 255.0 - avg;

      std::int8_t value;
      if (meta.mode == MapMode::kRaw) {
        // The mean truncated to a byte and stored in OccupancyGrid's int8
        // (so 128..255 read back as -128..-1, exactly as map_server does).
        value = static_cast<std::int8_t>(static_cast<std::uint8_t>(avg));
      } else {
        const double occ = (255.0 - avg) / 255.0;
        if (occ > meta.occupied_thresh) {
          value = kCellOccupied;
        } else if (occ < meta.free_thresh) {
          value = kCellFree;
        } else if (trinary || px.alpha < 1) {
          value = kCellUnknown;
        } else {
          const double ratio = (occ - meta.free_thresh) /
                               (meta.occupied_thresh - meta.free_thresh);
          value = static_cast<std::int8_t>(1.0 + 98.0 * ratio);  // 1..99
        }
      }
      // Image row 0 is the top; grid row 0 is the lowest.
      cells.at(c, img.rows - 1 - r) = value;
    }
  }
  return cells;
}

FloorMap read_floor_map(const std::string& yaml_path) {
  std::ifstream in = open_input(yaml_path);
  FloorMap map;
  map.meta = read_map_yaml(in, yaml_path);
  const std::string image_path = resolve_beside(yaml_path, map.meta.image);
  std::vector<std::uint8_t> bytes;
  {
    std::ifstream img;
    try {
      img = open_input(image_path);
    } catch (const Error& e) {
      throw Error(yaml_path, "key 'image': '" + image_path + "' " + e.what());
    }
    bytes.assign(std::istreambuf_iterator<char>(img),
                 std::istreambuf_iterator<char>());
    if (img.bad()) throw Error(image_path, "read error");
  }
  map.cells = decode_map_image(bytes, map.meta, image_path);
  if (map.meta.origin_yaw != 0.0)
    log_warning(yaml_path + ": origin yaw " +
                format_double(map.meta.origin_yaw) +
                " rad is ignored (floor grids are axis-aligned)");
  return map;
}

// ------------------------------------------------------------ writing ----

namespace {

// A YAML scalar for the image name, quoted when plain style would change it.
std::string yaml_scalar(const std::string& text) {
  if (text.find_first_of("\"\r\n") != std::string::npos)
    throw Error(text, "image name cannot be written in YAML");
  const bool plain =
      !text.empty() &&
      text.find_first_of("#:'[]{},&*!|>%@`") == std::string::npos &&
      text.front() != ' ' && text.back() != ' ' && text.front() != '-' &&
      text.front() != '?';
  return plain ? text : "\"" + text + "\"";
}

void check_cells(const FloorMap& map, const std::string& source) {
  const Grid2D<std::int8_t>& c = map.cells;
  if (c.width() <= 0 || c.height() <= 0)
    throw Error(source, "floor map is empty");
  if (c.data().size() != c.geometry().size())
    throw Error(source, "floor map cells do not match its size");
  if (!(c.resolution() > 0.0) || !std::isfinite(c.resolution()))
    throw Error(source, "floor map resolution must be positive");
}

void write_yaml_to(std::ostream& out, const FloorMap& map,
                   const std::string& image_name, const std::string& source) {
  check_cells(map, source);
  if (map.meta.provenance.find_first_of("\r\n") != std::string::npos)
    throw Error(source, "provenance must be a single line");
  const GridGeometry& g = map.cells.geometry();
  if (!map.meta.provenance.empty())
    out << "# provenance: " << map.meta.provenance << "\n";
  out << "image: " << yaml_scalar(image_name) << "\n"
      << "resolution: " << format_double(g.resolution) << "\n"
      << "origin: [" << format_double(g.origin.x()) << ", "
      << format_double(g.origin.y()) << ", "
      << format_double(map.meta.origin_yaw) << "]\n"
      << "negate: 0\n"
      << "occupied_thresh: 0.65\n"
      << "free_thresh: 0.196\n";
  if (!out) throw Error(source, "write failed");
}

void write_pgm_to(std::ostream& out, const FloorMap& map,
                  const std::string& source) {
  check_cells(map, source);
  check_meta(map.meta, source);
  const Grid2D<std::int8_t>& c = map.cells;
  out << "P5\n# CREATOR: tensorscan " << format_double(c.resolution())
      << " m/pix\n"
      << c.width() << " " << c.height() << "\n255\n";
  std::string row(static_cast<std::size_t>(c.width()), '\0');
  for (int j = c.height() - 1; j >= 0; --j) {  // top image row first
    for (int i = 0; i < c.width(); ++i) {
      const int v = c.at(i, j);
      unsigned char pixel = 205;  // unknown
      if (v >= 0 && v / 100.0 <= map.meta.free_thresh)
        pixel = 254;
      else if (v / 100.0 >= map.meta.occupied_thresh)
        pixel = 0;
      row[static_cast<std::size_t>(i)] = static_cast<char>(pixel);
    }
    out.write(row.data(), static_cast<std::streamsize>(row.size()));
  }
  if (!out) throw Error(source, "write failed");
}

}  // namespace

void write_map_yaml(std::ostream& out, const FloorMap& map,
                    const std::string& image_name) {
  write_yaml_to(out, map, image_name, "floor map output");
}

void write_map_pgm(std::ostream& out, const FloorMap& map) {
  write_pgm_to(out, map, "floor map output");
}

void write_floor_map(const std::string& yaml_path, const FloorMap& map) {
  const std::string ext = file_extension(yaml_path);
  if (ext != ".yaml" && ext != ".yml")
    throw Error(yaml_path,
                "a floor map is named by its .yaml file (the .pgm is written "
                "beside it)");
  const std::string pgm_path =
      yaml_path.substr(0, yaml_path.size() - ext.size()) + ".pgm";
  const std::size_t slash = pgm_path.find_last_of('/');
  const std::string image_name =
      slash == std::string::npos ? pgm_path : pgm_path.substr(slash + 1);
  check_cells(map, yaml_path);
  // The image first: a YAML on disk always has its image.
  write_atomic(pgm_path,
               [&](std::ostream& out) { write_pgm_to(out, map, pgm_path); });
  write_atomic(yaml_path, [&](std::ostream& out) {
    write_yaml_to(out, map, image_name, yaml_path);
  });
}

FloorMap make_floor_map(const GridGeometry& grid, std::int8_t fill) {
  FloorMap map;
  map.meta.resolution = grid.resolution;
  map.meta.origin_x = grid.origin.x();
  map.meta.origin_y = grid.origin.y();
  map.cells = Grid2D<std::int8_t>(grid, fill);
  return map;
}

}  // namespace ts
