#include "core/atomic_file.h"

#include <gtest/gtest.h>

#include "core/error.h"
#include "support/test_support.h"

namespace ts {
namespace {

using testing::TempDir;

TEST(AtomicFile, CommitRenamesIntoPlace) {
  TempDir dir;
  const std::string path = dir.file("out.txt");
  {
    AtomicFile f(path);
    f.stream() << "hello";
    EXPECT_FALSE(testing::file_exists(path));  // not visible before commit
    f.commit();
  }
  EXPECT_EQ(testing::read_file(path), "hello");
  EXPECT_EQ(testing::list_dir(dir.path()).size(), 1u);  // no temp left
}

TEST(AtomicFile, FailureLeavesOldContentAndNoTemp) {
  TempDir dir;
  const std::string path = dir.file("out.txt");
  testing::write_file(path, "old");
  try {
    write_atomic(path, [](std::ostream& out) {
      out << "partial";
      throw Error("x", "boom");
    });
    FAIL() << "expected an exception";
  } catch (const Error&) {
  }
  EXPECT_EQ(testing::read_file(path), "old");
  EXPECT_EQ(testing::list_dir(dir.path()), std::vector<std::string>{"out.txt"});
}

TEST(AtomicFile, MissingFolderIsAClearError) {
  TempDir dir;
  try {
    AtomicFile f(dir.file("no/such/out.txt"));
    FAIL();
  } catch (const Error& e) {
    EXPECT_NE(e.message().find("does not exist"), std::string::npos);
  }
}

TEST(AtomicFile, RefusesToOverwriteAnInput) {
  TempDir dir;
  const std::string path = dir.file("in.txt");
  testing::write_file(path, "x");
  EXPECT_THROW(check_not_input(path, {path}), Error);
  EXPECT_THROW(check_not_input(dir.path() + "/./in.txt", {path}), Error);
  EXPECT_NO_THROW(check_not_input(dir.file("other.txt"), {path}));
}

}  // namespace
}  // namespace ts

// Error messages name the output, not its temporary stand-in.
TEST(AtomicFile, FinalPathDropsTemporaryNames) {
  EXPECT_EQ(ts::final_path("out/.run.tmp.Ab12Cd/map.ot"), "out/run/map.ot");
  EXPECT_EQ(ts::final_path("/w/.scans.tmp.1L2Ca2/depth/0.000000.png"),
            "/w/scans/depth/0.000000.png");
  EXPECT_EQ(ts::final_path("dir/.map.ot.tmp.XyZ123"), "dir/map.ot");
  EXPECT_EQ(ts::final_path(".a.tmp.abcdef"), "a");
  // Not temporary names: kept as they are.
  EXPECT_EQ(ts::final_path("out/run/map.ot"), "out/run/map.ot");
  EXPECT_EQ(ts::final_path("out/.tmp.abcdef/x"), "out/.tmp.abcdef/x");
  EXPECT_EQ(ts::final_path("out/.a.tmp.abc/x"), "out/.a.tmp.abc/x");
  EXPECT_EQ(ts::final_path(""), "");
  EXPECT_EQ(ts::final_path("/"), "/");
}
