#pragma once
// The readers the fuzz harnesses drive (docs/fuzzing.md), as one table shared
// by the harnesses (fuzz/harness.cpp, built with TS_FUZZ=ON) and the
// regression test (tests/io/fuzz_regressions_test.cpp, normal build), so a
// saved input goes through exactly the code path that found it.
//
// Each entry hands an input's bytes to one reader. Some harnesses read a
// selector from the first byte (documented per entry in fuzz_readers.cpp).
// A reader refuses bad input by throwing ts::Error; anything else it throws
// is a finding.

#include <string>
#include <vector>

namespace ts::fuzz {

struct FuzzReader {
  const char* name;  // harness name: fuzz_<name>, fuzz/corpus/<name>/
  void (*read)(const std::string& bytes);
};

const std::vector<FuzzReader>& fuzz_readers();

// The entry named `name`, or nullptr.
const FuzzReader* find_fuzz_reader(const std::string& name);

// A scratch folder for the readers that take only paths, made on first use
// under $TMPDIR (or /tmp) and removed at exit.
const std::string& scratch_dir();

}  // namespace ts::fuzz
