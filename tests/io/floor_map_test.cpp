#include "io/floor_map.h"

#include <gtest/gtest.h>

#include <opencv2/core.hpp>
#include <opencv2/imgcodecs.hpp>
#include <random>
#include <sstream>

#include "core/error.h"
#include "support/test_support.h"

namespace ts {
namespace {

using testing::data_path;
using testing::TempDir;

// Runs `f`, expects a ts::Error whose file is `file` and whose message holds
// `part`.
template <typename F>
void expect_error(F&& f, const std::string& file, const std::string& part) {
  try {
    f();
  } catch (const Error& e) {
    EXPECT_EQ(e.file(), file);
    EXPECT_NE(std::string(e.what()).find(part), std::string::npos)
        << "message: " << e.what() << "\nexpected to contain: " << part;
    return;
  }
  ADD_FAILURE() << "expected a ts::Error containing '" << part << "'";
}

std::vector<std::int8_t> cells_of(const FloorMap& map) {
  return map.cells.data();
}

// map_server's own test maps, with the arrays its tests assert (row-major,
// lower-left pixel first), as listed in
// tests/data/real/map_server_test/README.md.
TEST(FloorMap, ReadsMapServerTestMap) {
  const FloorMap map =
      read_floor_map(data_path("real/map_server_test/testmap.yaml"));
  const std::vector<std::int8_t> expected = {
      0,   0,   0,   0,   0, 0, 0,   0,   0,   0,  //
      100, 100, 100, 100, 0, 0, 100, 100, 100, 0,  //
      100, 100, 100, 100, 0, 0, 100, 100, 100, 0,  //
      100, 0,   0,   0,   0, 0, 0,   0,   0,   0,  //
      100, 0,   0,   0,   0, 0, 0,   0,   0,   0,  //
      100, 0,   0,   0,   0, 0, 100, 100, 0,   0,  //
      100, 0,   0,   0,   0, 0, 100, 100, 0,   0,  //
      100, 0,   0,   0,   0, 0, 100, 100, 0,   0,  //
      100, 0,   0,   0,   0, 0, 100, 100, 0,   0,  //
      100, 0,   0,   0,   0, 0, 0,   0,   0,   0,  //
  };
  EXPECT_EQ(map.cells.width(), 10);
  EXPECT_EQ(map.cells.height(), 10);
  EXPECT_EQ(cells_of(map), expected);
  EXPECT_EQ(map.cells.resolution(), 0.1);
  EXPECT_EQ(map.cells.origin(), Eigen::Vector2d(2.0, 3.0));
  EXPECT_EQ(map.meta.origin_yaw, 1.0);
  EXPECT_EQ(map.meta.image, "testmap.png");
  EXPECT_FALSE(map.meta.negate);
  EXPECT_EQ(map.meta.occupied_thresh, 0.65);
  EXPECT_EQ(map.meta.free_thresh, 0.196);
  EXPECT_EQ(map.meta.mode, MapMode::kTrinary);
}

TEST(FloorMap, ReadsMapServerNegatedTestMap) {
  const FloorMap map =
      read_floor_map(data_path("real/map_server_test/testmap2.yaml"));
  const std::int8_t X = 100;
  const std::vector<std::int8_t> expected = {
      X, X, X, X, X, X, X, X, X, X, X, X,  //
      X, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0, X,  //
      X, 0, X, X, X, X, X, X, X, X, 0, X,  //
      X, 0, X, 0, 0, 0, 0, 0, 0, X, 0, X,  //
      X, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0, X,  //
      X, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0, X,  //
      X, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0, X,  //
      X, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0, X,  //
      X, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0, X,  //
      X, 0, X, 0, 0, 0, 0, 0, 0, X, 0, X,  //
      X, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0, X,  //
      X, X, X, X, X, X, X, X, X, X, X, X,  //
  };
  EXPECT_EQ(map.cells.width(), 12);
  EXPECT_EQ(map.cells.height(), 12);
  EXPECT_EQ(cells_of(map), expected);
  EXPECT_EQ(map.cells.resolution(), 0.1);
  EXPECT_EQ(map.cells.origin(), Eigen::Vector2d(-2.0, -3.0));
  EXPECT_EQ(map.meta.origin_yaw, -1.0);
  EXPECT_TRUE(map.meta.negate);
  EXPECT_EQ(map.meta.occupied_thresh, 0.5);
  EXPECT_EQ(map.meta.free_thresh, 0.2);
}

// The Willow Garage map, checked pixel by pixel against its raw P5 bytes:
// map_server thresholds on gray p are occ = (255 - p) / 255 > 0.65 and
// < 0.196, i.e. p < 89.25 occupied and p > 205.02 free.
TEST(FloorMap, ReadsWillowGarageMap) {
  const std::string yaml = data_path("real/willow/willow-2010-02-18-0.10.yaml");
  const FloorMap map = read_floor_map(yaml);
  ASSERT_EQ(map.cells.width(), 566);
  ASSERT_EQ(map.cells.height(), 608);
  EXPECT_EQ(map.cells.resolution(), 0.1);
  EXPECT_EQ(map.cells.origin(), Eigen::Vector2d(0.0, 0.0));

  const std::string pgm =
      testing::read_file(data_path("real/willow/willow-2010-02-18-0.10.pgm"));
  const std::string header_end = "566 608\n255\n";
  const std::size_t start = pgm.find(header_end) + header_end.size();
  ASSERT_EQ(pgm.size() - start, 566u * 608u);
  std::size_t free = 0, occupied = 0, unknown = 0, mismatches = 0;
  for (int r = 0; r < 608; ++r) {
    for (int c = 0; c < 566; ++c) {
      const int p = static_cast<unsigned char>(pgm[start + r * 566 + c]);
      const int expected = p <= 89 ? 100 : p >= 206 ? 0 : -1;
      const int got = map.cells.at(c, 607 - r);  // rows flipped
      mismatches += got != expected;
      free += got == 0;
      occupied += got == 100;
      unknown += got == -1;
    }
  }
  EXPECT_EQ(mismatches, 0u);
  EXPECT_EQ(free + occupied + unknown, 566u * 608u);
  // The map is a smoothed (GIMP-edited) grid: most walls are mid-gray and
  // read as unknown with the default thresholds; counts from the raw bytes
  // (python3: sum(p <= 89), sum(p >= 206), the rest).
  EXPECT_EQ(occupied, 544u);
  EXPECT_EQ(free, 109207u);
  EXPECT_EQ(unknown, 234377u);
}

FloorMap random_trinary_map() {
  GridGeometry g;
  g.width = 13;
  g.height = 7;
  g.resolution = 0.05;
  g.origin = Eigen::Vector2d(-1.25, 0.1 + 0.2);
  FloorMap map = make_floor_map(g, kCellUnknown);
  std::mt19937 rng(7);
  const std::int8_t values[] = {kCellFree, kCellOccupied, kCellUnknown};
  for (auto& v : map.cells.data()) v = values[rng() % 3];
  map.meta.provenance = "map-project 0.1.0 resolution=0.05 input=map.ot";
  return map;
}

TEST(FloorMap, WriteReadRoundTripIsExact) {
  TempDir dir;
  const FloorMap map = random_trinary_map();
  write_floor_map(dir.file("floor.yaml"), map);
  EXPECT_EQ(testing::list_dir(dir.path()),
            (std::vector<std::string>{"floor.pgm", "floor.yaml"}));

  const FloorMap back = read_floor_map(dir.file("floor.yaml"));
  EXPECT_EQ(cells_of(back), cells_of(map));
  EXPECT_TRUE(back.cells.geometry().same_as(map.cells.geometry()));
  EXPECT_EQ(back.meta.provenance, map.meta.provenance);
  EXPECT_EQ(back.meta.image, "floor.pgm");

  EXPECT_EQ(testing::read_file(dir.file("floor.yaml")),
            "# provenance: map-project 0.1.0 resolution=0.05 input=map.ot\n"
            "image: floor.pgm\n"
            "resolution: 0.05\n"
            "origin: [-1.25, 0.30000000000000004, 0]\n"
            "negate: 0\n"
            "occupied_thresh: 0.65\n"
            "free_thresh: 0.196\n");

  // map_saver's pixel values, top image row = highest grid row.
  const std::string pgm = testing::read_file(dir.file("floor.pgm"));
  const std::string header =
      "P5\n# CREATOR: tensorscan 0.05 m/pix\n13 7\n255\n";
  ASSERT_EQ(pgm.substr(0, header.size()), header);
  ASSERT_EQ(pgm.size(), header.size() + 13u * 7u);
  for (int r = 0; r < 7; ++r) {
    for (int c = 0; c < 13; ++c) {
      const int v = map.cells.at(c, 6 - r);
      const int expected = v == kCellFree ? 254 : v == kCellOccupied ? 0 : 205;
      EXPECT_EQ(static_cast<unsigned char>(pgm[header.size() + r * 13 + c]),
                expected);
    }
  }

  // Deterministic: a second write gives the same bytes.
  TempDir other;
  write_floor_map(other.file("floor.yaml"), back);
  EXPECT_EQ(testing::read_file(other.file("floor.pgm")), pgm);
}

TEST(FloorMap, YawAndNoProvenanceRoundTrip) {
  TempDir dir;
  FloorMap map = random_trinary_map();
  map.meta.provenance.clear();
  map.meta.origin_yaw = -0.7;
  write_floor_map(dir.file("m.yml"), map);
  const std::string yaml = testing::read_file(dir.file("m.yml"));
  EXPECT_EQ(yaml.find("provenance"), std::string::npos);
  const FloorMap back = read_floor_map(dir.file("m.yml"));
  EXPECT_EQ(back.meta.origin_yaw, -0.7);
  EXPECT_EQ(cells_of(back), cells_of(map));
}

TEST(FloorMap, PgmClassifiesUndecidedValuesByThresholds) {
  FloorMap map = make_floor_map(GridGeometry{8, 1, 0.1, {0, 0}}, 0);
  map.cells.data() = {0, 19, 20, 64, 65, 100, -1, 50};
  std::ostringstream out;
  write_map_pgm(out, map);
  const std::string pgm = out.str();
  const std::string pixels = pgm.substr(pgm.size() - 8);
  EXPECT_EQ(std::vector<unsigned char>(pixels.begin(), pixels.end()),
            (std::vector<unsigned char>{254, 254, 205, 205, 0, 0, 205, 205}));
}

TEST(FloorMap, WriterRejectsBadNamesAndEmptyMaps) {
  TempDir dir;
  const FloorMap map = random_trinary_map();
  expect_error([&] { write_floor_map(dir.file("floor.pgm"), map); },
               dir.file("floor.pgm"), ".yaml");
  FloorMap empty;
  expect_error([&] { write_floor_map(dir.file("e.yaml"), empty); },
               dir.file("e.yaml"), "empty");
  EXPECT_TRUE(testing::list_dir(dir.path()).empty());
}

// --- YAML parsing ---------------------------------------------------------

const char* kTestYaml =
    "image: testmap.png\n"
    "resolution: 0.1\n"
    "origin: [2.0, 3.0, 1.0]\n"
    "negate: 0\n"
    "occupied_thresh: 0.65\n"
    "free_thresh: 0.196\n";

MapYaml parse(const std::string& text) {
  std::istringstream in(text);
  return read_map_yaml(in, "m.yaml");
}

TEST(MapYaml, EveryRequiredKeyIsRequired) {
  for (const std::string key : {"image", "resolution", "origin", "negate",
                                "occupied_thresh", "free_thresh"}) {
    SCOPED_TRACE(key);
    std::string text = kTestYaml;
    const std::size_t at = text.find(key + ":");
    text.erase(at, text.find('\n', at) + 1 - at);
    expect_error([&] { parse(text); }, "m.yaml",
                 "lacks the required key '" + key + "'");
  }
}

// Replaces the value line of `key` in kTestYaml.
std::string with_line(const std::string& key, const std::string& line) {
  std::string text = kTestYaml;
  const std::size_t at = text.find(key + ":");
  if (at == std::string::npos) return text + line + "\n";
  text.replace(at, text.find('\n', at) - at, line);
  return text;
}

TEST(MapYaml, InvalidValuesNameTheKey) {
  struct Case {
    std::string key, line, message;
  };
  const std::vector<Case> cases = {
      {"resolution", "resolution: abc", "key 'resolution' (line 2)"},
      {"resolution", "resolution: -0.1", "must be positive"},
      {"resolution", "resolution:", "key 'resolution' (line 2) has no value"},
      {"origin", "origin: [1, 2]", "key 'origin' (line 3)"},
      {"origin", "origin: 1, 2, 3", "must be a list"},
      {"origin", "origin: [1, x, 3]", "key 'origin'"},
      {"negate", "negate: maybe", "key 'negate' (line 4)"},
      {"occupied_thresh", "occupied_thresh: 1.5", "must be in [0, 1]"},
      {"free_thresh", "free_thresh: -0.1", "must be in [0, 1]"},
      {"free_thresh", "free_thresh: 0.7", "must be below occupied_thresh"},
      {"free_thresh", "free_thresh: 0.65", "must be below occupied_thresh"},
      {"mode", "mode: fancy", "must be trinary, scale or raw"},
      {"image", "image: \"\"", "is empty"},
      {"negate", "negate: 0\nnegate: 1", "line 5: key 'negate' appears twice"},
      {"origin", "origin:\n  - 1\n  - 2", "line 4: indented YAML"},
      {"negate", "negate 0", "line 4: expected 'key: value'"},
  };
  for (const Case& c : cases) {
    SCOPED_TRACE(c.line);
    expect_error([&] { parse(with_line(c.key, c.line)); }, "m.yaml", c.message);
  }
}

TEST(MapYaml, CommentsQuotesModesAndProvenance) {
  const MapYaml m = parse(
      "# provenance: map-project 0.1.0 a=b\n"
      "---\n"
      "image: \"my map #1.pgm\"  # the image\n"
      "resolution: 0.025 # metres\r\n"
      "origin: [ -1.5 , 2,0.25 ]\n"
      "negate: true\n"
      "occupied_thresh: 0.9\n"
      "free_thresh: 0.1\n"
      "mode: scale\n"
      "extra_key: ignored\n");
  EXPECT_EQ(m.provenance, "map-project 0.1.0 a=b");
  EXPECT_EQ(m.image, "my map #1.pgm");
  EXPECT_EQ(m.resolution, 0.025);
  EXPECT_EQ(m.origin_x, -1.5);
  EXPECT_EQ(m.origin_y, 2.0);
  EXPECT_EQ(m.origin_yaw, 0.25);
  EXPECT_TRUE(m.negate);
  EXPECT_EQ(m.occupied_thresh, 0.9);
  EXPECT_EQ(m.free_thresh, 0.1);
  EXPECT_EQ(m.mode, MapMode::kScale);
  EXPECT_EQ(parse(with_line("mode", "mode: raw")).mode, MapMode::kRaw);
  EXPECT_EQ(parse(with_line("mode", "mode: trinary")).mode, MapMode::kTrinary);
  EXPECT_TRUE(parse(with_line("negate", "negate: 1")).negate);
  EXPECT_FALSE(parse(with_line("negate", "negate: false")).negate);
}

// --- image decoding (map_server semantics) --------------------------------

std::vector<std::uint8_t> encode_png(const cv::Mat& img) {
  std::vector<std::uint8_t> bytes;
  EXPECT_TRUE(cv::imencode(".png", img, bytes));
  return bytes;
}

std::vector<std::uint8_t> gray_pgm(const std::vector<std::uint8_t>& row) {
  const std::string header = "P5\n" + std::to_string(row.size()) + " 1\n255\n";
  std::vector<std::uint8_t> b(header.begin(), header.end());
  b.insert(b.end(), row.begin(), row.end());
  return b;
}

MapYaml meta_with(MapMode mode, bool negate = false) {
  MapYaml m;
  m.mode = mode;
  m.negate = negate;
  return m;
}

std::vector<std::int8_t> decode(const std::vector<std::uint8_t>& bytes,
                                const MapYaml& meta) {
  return decode_map_image(bytes, meta, "img").data();
}

TEST(MapImage, GrayThresholdsNegateScaleAndRaw) {
  // occ = (255 - p) / 255: 89 -> 0.651 (> 0.65), 90 -> 0.647,
  // 205 -> 0.19608 (not < 0.196), 206 -> 0.192.
  const auto bytes = gray_pgm({0, 89, 90, 128, 205, 206, 255});
  EXPECT_EQ(decode(bytes, meta_with(MapMode::kTrinary)),
            (std::vector<std::int8_t>{100, 100, -1, -1, -1, 0, 0}));
  // Negated: the mean becomes 255 - p.
  EXPECT_EQ(decode(bytes, meta_with(MapMode::kTrinary, true)),
            (std::vector<std::int8_t>{0, -1, -1, -1, 100, 100, 100}));
  // Scale: 1 + 98 (occ - free) / (occupied - free), truncated;
  // p = 128: occ = 0.49804, ratio = 0.66528 -> 66.
  EXPECT_EQ(decode(bytes, meta_with(MapMode::kScale)),
            (std::vector<std::int8_t>{100, 100, 98, 66, 1, 0, 0}));
  // Raw: the byte itself, in OccupancyGrid's int8 (so 205 -> -51).
  EXPECT_EQ(decode(bytes, meta_with(MapMode::kRaw)),
            (std::vector<std::int8_t>{0, 89, 90, -128, -51, -50, -1}));
  EXPECT_EQ(decode(bytes, meta_with(MapMode::kRaw, true)),
            (std::vector<std::int8_t>{-1, -90, -91, 127, 50, 49, 0}));
}

TEST(MapImage, RowsAreFlippedAndGeometryComesFromMeta) {
  cv::Mat img(2, 3, CV_8UC1, cv::Scalar(255));
  img.at<std::uint8_t>(0, 2) = 0;  // top-right pixel
  MapYaml meta;
  meta.resolution = 0.2;
  meta.origin_x = -1;
  meta.origin_y = 4;
  const Grid2D<std::int8_t> g = decode_map_image(encode_png(img), meta, "i");
  EXPECT_EQ(g.width(), 3);
  EXPECT_EQ(g.height(), 2);
  EXPECT_EQ(g.at(2, 1), kCellOccupied);  // highest grid row, last column
  EXPECT_EQ(g.at(2, 0), kCellFree);
  EXPECT_EQ(g.resolution(), 0.2);
  EXPECT_EQ(g.origin(), Eigen::Vector2d(-1, 4));
}

TEST(MapImage, ColourAndAlphaAsMapServer) {
  // OpenCV order B, G, R (, A).
  cv::Mat rgb(1, 3, CV_8UC3);
  rgb.at<cv::Vec3b>(0, 0) = {0, 0, 255};    // pure red: mean 85 -> occ
  rgb.at<cv::Vec3b>(0, 1) = {0, 200, 200};  // mean 133.3, blue 0
  rgb.at<cv::Vec3b>(0, 2) = {200, 200, 0};  // mean 133.3, blue 200
  const auto rgb_png = encode_png(rgb);
  EXPECT_EQ(decode(rgb_png, meta_with(MapMode::kTrinary)),
            (std::vector<std::int8_t>{100, -1, -1}));
  // In scale mode map_server takes the pixel's last byte (blue, in its RGB
  // order) as alpha even without an alpha channel: blue 0 -> unknown.
  // occ = 0.47712, ratio 0.61921 -> 61.
  EXPECT_EQ(decode(rgb_png, meta_with(MapMode::kScale)),
            (std::vector<std::int8_t>{100, -1, 61}));

  cv::Mat rgba(1, 3, CV_8UC4);
  rgba.at<cv::Vec4b>(0, 0) = {255, 255, 255, 0};    // white, transparent
  rgba.at<cv::Vec4b>(0, 1) = {128, 128, 128, 0};    // mid gray, transparent
  rgba.at<cv::Vec4b>(0, 2) = {128, 128, 128, 255};  // mid gray, opaque
  const auto rgba_png = encode_png(rgba);
  // Trinary averages alpha in: (3*255 + 0) / 4 = 191.25 -> occ 0.25.
  // (3*128 + 255) / 4 = 159.75 -> occ 0.374.
  EXPECT_EQ(decode(rgba_png, meta_with(MapMode::kTrinary)),
            (std::vector<std::int8_t>{-1, -1, -1}));
  // Scale excludes alpha from the mean; alpha 0 makes undecided unknown.
  EXPECT_EQ(decode(rgba_png, meta_with(MapMode::kScale)),
            (std::vector<std::int8_t>{0, -1, 66}));
  EXPECT_EQ(decode(rgba_png, meta_with(MapMode::kRaw)),
            (std::vector<std::int8_t>{-1, -128, -128}));
}

TEST(MapImage, GrayAlphaPngAsMapServer) {
  // A 3x1 gray+alpha PNG (colour type 4), pixels (gray, alpha) =
  // (255, 0), (255, 255), (128, 255), written with Python's zlib.
  const std::vector<std::uint8_t> png = {
      0x89, 0x50, 0x4e, 0x47, 0x0d, 0x0a, 0x1a, 0x0a, 0x00, 0x00, 0x00, 0x0d,
      0x49, 0x48, 0x44, 0x52, 0x00, 0x00, 0x00, 0x03, 0x00, 0x00, 0x00, 0x01,
      0x08, 0x04, 0x00, 0x00, 0x00, 0xb1, 0xe9, 0xdc, 0x3f, 0x00, 0x00, 0x00,
      0x0f, 0x49, 0x44, 0x41, 0x54, 0x78, 0xda, 0x63, 0xf8, 0xcf, 0xf0, 0xff,
      0x7f, 0xc3, 0x7f, 0x00, 0x0e, 0xf9, 0x04, 0x7d, 0x79, 0x7d, 0xe5, 0xae,
      0x00, 0x00, 0x00, 0x00, 0x49, 0x45, 0x4e, 0x44, 0xae, 0x42, 0x60, 0x82};
  // Trinary: means (3*255+0)/4 = 191.25, 255, (3*128+255)/4 = 159.75.
  EXPECT_EQ(decode(png, meta_with(MapMode::kTrinary)),
            (std::vector<std::int8_t>{-1, 0, -1}));
  EXPECT_EQ(decode(png, meta_with(MapMode::kScale)),
            (std::vector<std::int8_t>{0, 0, 66}));
}

TEST(MapImage, BadImagesAreClearErrors) {
  const MapYaml meta;
  // PGM whose header promises more pixels than it holds.
  auto pgm = gray_pgm({1, 2, 3, 4, 5, 6});
  pgm[3] = '9';  // "P5\n9 1\n..." instead of 6 x 1
  expect_error([&] { decode(pgm, meta); }, "img",
               "PGM data is truncated: the header says 9x1 (9 pixel bytes), "
               "found 6");
  expect_error([&] { decode(gray_pgm({}), meta); }, "img",
               "PGM has an implausible size 0x1");

  const std::string png_text =
      testing::read_file(data_path("real/map_server_test/testmap.png"));
  std::vector<std::uint8_t> png(png_text.begin(), png_text.end());
  const std::vector<std::uint8_t> cut(png.begin(), png.begin() + 100);
  expect_error([&] { decode(cut, meta); }, "img", "PNG is truncated");
  std::vector<std::uint8_t> flipped = png;
  flipped[130] ^= 0x40;  // inside the IDAT chunk (bytes 114..175)
  expect_error([&] { decode(flipped, meta); }, "img", "CRC mismatch");

  const std::vector<std::uint8_t> garbage = {'n', 'o', 't', ' ', 'a', 'n',
                                             ' ', 'i', 'm', 'a', 'g', 'e'};
  expect_error([&] { decode(garbage, meta); }, "img",
               "cannot decode the map image");

  const cv::Mat deep(2, 2, CV_16UC1, cv::Scalar(1000));
  expect_error([&] { decode(encode_png(deep), meta); }, "img", "16-bit");

  MapYaml bad = meta;
  bad.free_thresh = 0.8;
  expect_error([&] { decode(gray_pgm({1}), bad); }, "img",
               "must be below occupied_thresh");
}

TEST(FloorMap, FileErrorsNameTheFile) {
  TempDir dir;
  expect_error([&] { read_floor_map(dir.file("none.yaml")); },
               dir.file("none.yaml"), "cannot open");

  // The image the YAML names does not exist.
  testing::write_file(dir.file("a.yaml"), with_line("image", "image: a.pgm"));
  expect_error([&] { read_floor_map(dir.file("a.yaml")); }, dir.file("a.yaml"),
               "key 'image': '" + dir.file("a.pgm") + "'");

  // A PGM whose size disagrees with its header: the error names the image.
  const auto pgm = gray_pgm({254, 254, 0});
  std::string text(pgm.begin(), pgm.end());
  text.replace(3, 1, "4");
  testing::write_file(dir.file("a.pgm"), text);
  expect_error([&] { read_floor_map(dir.file("a.yaml")); }, dir.file("a.pgm"),
               "truncated");

  // A YAML error names the YAML.
  testing::write_file(dir.file("b.yaml"),
                      with_line("resolution", "resolution: fast"));
  expect_error([&] { read_floor_map(dir.file("b.yaml")); }, dir.file("b.yaml"),
               "key 'resolution'");
}

}  // namespace
}  // namespace ts
