// RunFolder: an output folder written as a whole. Nothing appears at the
// destination before commit(); an abandoned folder leaves nothing behind;
// an existing folder is refused without force, and with force replaced only
// when it holds the marker file (one of ours).

#include "explore/run_folder.h"

#include <gtest/gtest.h>

#include "core/error.h"
#include "support/test_support.h"

namespace ts {
namespace {

using testing::file_exists;
using testing::list_dir;
using testing::read_file;
using testing::TempDir;
using testing::write_file;

TEST(RunFolder, AppearsWholeOnCommitOnly) {
  TempDir dir;
  const std::string out = dir.file("run");
  {
    RunFolder f(out, false, "run.json");
    write_file(f.file("run.json"), "{}");
    write_file(f.file("a.txt"), "a");
    EXPECT_FALSE(file_exists(out));
    f.commit();
  }
  EXPECT_EQ(list_dir(out), (std::vector<std::string>{"a.txt", "run.json"}));
  EXPECT_EQ(list_dir(dir.path()), (std::vector<std::string>{"run"}));
}

TEST(RunFolder, AnAbandonedFolderLeavesNothing) {
  TempDir dir;
  {
    RunFolder f(dir.file("run"), false, "run.json");
    write_file(f.file("a.txt"), "a");
  }
  EXPECT_TRUE(list_dir(dir.path()).empty());
}

TEST(RunFolder, RefusesAnExistingFolderWithoutForce) {
  TempDir dir;
  const std::string out = dir.file("run");
  {
    RunFolder f(out, false, "run.json");
    write_file(f.file("run.json"), "1");
    f.commit();
  }
  EXPECT_THROW(RunFolder(out, false, "run.json"), Error);
  // An empty folder is no problem.
  TempDir empty;
  RunFolder ok(empty.path(), false, "run.json");
  write_file(ok.file("run.json"), "2");
  ok.commit();
  EXPECT_EQ(read_file(empty.path() + "/run.json"), "2");
}

TEST(RunFolder, ForceReplacesOnlyItsOwnKind) {
  TempDir dir;
  const std::string out = dir.file("run");
  {
    RunFolder f(out, false, "run.json");
    write_file(f.file("run.json"), "old");
    write_file(f.file("old.txt"), "x");
    f.commit();
  }
  {
    RunFolder f(out, true, "run.json");
    write_file(f.file("run.json"), "new");
    // Until the commit the old folder stays as it was.
    EXPECT_EQ(read_file(out + "/run.json"), "old");
    f.commit();
  }
  EXPECT_EQ(list_dir(out), (std::vector<std::string>{"run.json"}));
  EXPECT_EQ(read_file(out + "/run.json"), "new");
  EXPECT_EQ(list_dir(dir.path()), (std::vector<std::string>{"run"}));
  // Someone else's folder is never replaced.
  const std::string other = dir.file("other");
  testing::run("mkdir " + testing::quote(other));
  write_file(other + "/notes.txt", "keep");
  EXPECT_THROW(RunFolder(other, true, "run.json"), Error);
  EXPECT_EQ(read_file(other + "/notes.txt"), "keep");
}

TEST(RunFolder, ReportsAMissingOrFileParent) {
  TempDir dir;
  EXPECT_THROW(RunFolder(dir.file("missing/run"), false, "run.json"), Error);
  write_file(dir.file("plain"), "x");
  try {
    RunFolder f(dir.file("plain/run"), false, "run.json");
    FAIL() << "no error";
  } catch (const Error& e) {
    EXPECT_NE(e.message().find("is not a folder"), std::string::npos)
        << e.message();
  }
  EXPECT_THROW(RunFolder(dir.file("plain"), true, "run.json"), Error);
}

}  // namespace
}  // namespace ts
