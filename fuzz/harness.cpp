// One libFuzzer harness; fuzz/CMakeLists.txt builds it once per reader with
// TS_FUZZ_READER set to the reader's name in fuzz_readers.cpp. ts::Error (the
// reader refusing bad input, with a one-line message) is the expected
// outcome of garbage; any other exception aborts, and so is a finding, as
// are crashes, sanitizer reports, time-outs and allocations over
// libFuzzer's -rss_limit_mb / -malloc_limit_mb.

#include <cstddef>
#include <cstdint>
#include <cstdio>
#include <cstdlib>
#include <exception>
#include <string>
#include <typeinfo>

#include "core/error.h"
#include "fuzz_readers.h"

#ifndef TS_FUZZ_READER
#error "TS_FUZZ_READER must name a reader of fuzz_readers.cpp"
#endif

namespace {

const ts::fuzz::FuzzReader& reader() {
  static const ts::fuzz::FuzzReader* r =
      ts::fuzz::find_fuzz_reader(TS_FUZZ_READER);
  if (!r) {
    std::fprintf(stderr, "fuzz: no reader named %s\n", TS_FUZZ_READER);
    std::abort();
  }
  return *r;
}

}  // namespace

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data,
                                      std::size_t size) {
  const std::string bytes(reinterpret_cast<const char*>(data), size);
  try {
    reader().read(bytes);
  } catch (const ts::Error& e) {
    const std::string m = e.message();
    if (m.empty() || m.find('\n') != std::string::npos) {
      std::fprintf(stderr, "fuzz: finding: error message not one line: '%s'\n",
                   m.c_str());
      std::abort();
    }
  } catch (const std::exception& e) {
    std::fprintf(stderr, "fuzz: finding: %s escaped the reader: %s\n",
                 typeid(e).name(), e.what());
    std::abort();
  } catch (...) {
    std::fprintf(stderr, "fuzz: finding: a non-std exception escaped\n");
    std::abort();
  }
  return 0;
}
