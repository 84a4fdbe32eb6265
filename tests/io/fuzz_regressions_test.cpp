// Every input the fuzz harnesses (fuzz/, docs/fuzzing.md) found a crash,
// sanitizer report, escaped exception or runaway allocation with is kept in
// tests/data/fuzz_regressions/<harness>/; here each goes through the same
// reader entry (fuzz/fuzz_readers.cpp) in the normal build and must be
// refused with ts::Error and a one-line message. Under scripts/test
// --sanitize the same inputs also run with ASan and UBSan.

#include <gtest/gtest.h>

#include <algorithm>
#include <filesystem>
#include <fstream>
#include <sstream>
#include <string>
#include <vector>

#include "core/error.h"
#include "fuzz_readers.h"
#include "support/test_support.h"

namespace ts {
namespace {

namespace fs = std::filesystem;

// The number of saved findings (update when adding one).
constexpr int kSavedInputs = 17;

const fs::path kRegressions = fs::path(TS_TEST_DATA_DIR) / "fuzz_regressions";

std::string slurp(const fs::path& p) {
  std::ifstream in(p, std::ios::binary);
  std::ostringstream s;
  s << in.rdbuf();
  return s.str();
}

std::vector<fs::path> sorted_entries(const fs::path& dir) {
  std::vector<fs::path> out;
  for (const auto& e : fs::directory_iterator(dir)) out.push_back(e.path());
  std::sort(out.begin(), out.end());
  return out;
}

TEST(FuzzRegressions, EveryFolderNamesAHarness) {
  ASSERT_TRUE(fs::is_directory(kRegressions));
  for (const fs::path& dir : sorted_entries(kRegressions)) {
    if (!fs::is_directory(dir)) continue;  // README.md
    EXPECT_NE(fuzz::find_fuzz_reader(dir.filename().string()), nullptr)
        << dir;
  }
}

TEST(FuzzRegressions, EverySavedInputIsRefusedWithOneLine) {
  int inputs = 0;
  for (const fs::path& dir : sorted_entries(kRegressions)) {
    if (!fs::is_directory(dir)) continue;
    const fuzz::FuzzReader* reader =
        fuzz::find_fuzz_reader(dir.filename().string());
    ASSERT_NE(reader, nullptr) << dir;
    for (const fs::path& file : sorted_entries(dir)) {
      SCOPED_TRACE(file.string());
      const std::string bytes = slurp(file);
      ++inputs;
      try {
        reader->read(bytes);
        ADD_FAILURE() << "accepted, expected ts::Error";
      } catch (const Error& e) {
        const std::string m = e.message();
        EXPECT_FALSE(m.empty());
        EXPECT_EQ(m.find('\n'), std::string::npos) << m;
      }
      // Any other exception escapes and fails the test by itself.
    }
  }
  EXPECT_EQ(inputs, kSavedInputs);
}

}  // namespace
}  // namespace ts
