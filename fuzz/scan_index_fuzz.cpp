// libFuzzer harness: the column tables of logged scan folders (io/scan_log.h):
// depth.txt and clouds.txt ("timestamp file"), groundtruth.txt (TUM) and
// pose.txt ("tx ty tz qx qy qz qw"), read by ScanLog::open, which takes only
// a folder. The first byte chooses which table the rest of the input is; the
// other files of the folder are fixed and valid. Only the index is read
// (no images), so the depth/ files are empty.
#include <sys/stat.h>

#include <cstdio>

#include "fuzz_support.h"
#include "io/scan_log.h"

using namespace ts;

namespace {

const char kTruth[] =
    "# timestamp tx ty tz qx qy qz qw\n"
    "1.0 0 0 0 0 0 0 1\n2.0 0.1 0 0 0 0 0 1\n3.0 0.2 0 0 0 0 0.7071068 "
    "0.7071068\n";
const char kDepthTxt[] =
    "# timestamp filename\n1.0 depth/1.png\n2.01 depth/2.png\n3.0 "
    "depth/3.png\n";

// A fresh folder per layout (1 TUM, 2 simple, 3 clouds, 4 stamped), made once.
std::string folder(int layout) {
  const std::string dir =
      fuzz::ScratchDir::path() + "/layout" + std::to_string(layout);
  struct stat st {};
  if (stat(dir.c_str(), &st) == 0) return dir;
  mkdir(dir.c_str(), 0700);
  if (layout != 3) {
    mkdir((dir + "/depth").c_str(), 0700);
    for (const char* f : {"1.png", "2.png", "3.png"})
      fuzz::ScratchDir::write("layout" + std::to_string(layout) + "/depth/" + f,
                              "");
  }
  return dir;
}

void put(int layout, const std::string& name, const std::string& bytes) {
  fuzz::ScratchDir::write("layout" + std::to_string(layout) + "/" + name,
                          bytes);
}

}  // namespace

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data,
                                      std::size_t size) {
  if (size < 1) return 0;
  const int which = data[0] % 5;
  const std::string rest = fuzz::as_string(data + 1, size - 1);
  ScanLogOptions options;
  options.intrinsics = CameraIntrinsics{};  // no intrinsics.json needed
  int layout = 1;
  switch (which) {
    case 0:  // depth.txt of a TUM RGB-D folder
      folder(layout = 1);
      put(1, "depth.txt", rest);
      put(1, "groundtruth.txt", kTruth);
      break;
    case 1:  // groundtruth.txt of a TUM RGB-D folder
      folder(layout = 1);
      put(1, "depth.txt", kDepthTxt);
      put(1, "groundtruth.txt", rest);
      break;
    case 2:  // pose.txt of the simple layout
      folder(layout = 2);
      put(2, "pose.txt", rest);
      break;
    case 3:  // clouds.txt of the point-cloud layout
      folder(layout = 3);
      put(3, "clouds.txt", rest);
      put(3, "groundtruth.txt", kTruth);
      break;
    case 4:  // groundtruth.txt of the stamped-files layout
      folder(layout = 4);
      put(4, "groundtruth.txt", rest);
      break;
  }
  const std::string dir = folder(layout);
  fuzz::expect_clean([&] { (void)ScanLog::open(dir, options); });
  return 0;
}
