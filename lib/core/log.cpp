#include "core/log.h"

#include <unistd.h>

#include <cstdio>
#include <iostream>

namespace ts {
namespace {
LogLevel g_level = LogLevel::kInfo;
std::string g_prefix = "tensorscan";
}  // namespace

void set_log_level(LogLevel level) { g_level = level; }
LogLevel log_level() { return g_level; }
void set_log_prefix(const std::string& prefix) { g_prefix = prefix; }

void log_message(LogLevel level, const std::string& message) {
  if (static_cast<int>(level) > static_cast<int>(g_level)) return;
  const char* tag = "";
  switch (level) {
    case LogLevel::kError:
      tag = "error: ";
      break;
    case LogLevel::kWarning:
      tag = "warning: ";
      break;
    case LogLevel::kDebug:
      tag = "debug: ";
      break;
    case LogLevel::kInfo:
      break;
  }
  std::cerr << g_prefix << ": " << tag << message << '\n';
}

Progress::Progress(std::string label, std::size_t total,
                   std::size_t plain_every)
    : label_(std::move(label)),
      total_(total),
      plain_every_(plain_every ? plain_every : (total >= 10 ? total / 10 : 1)),
      tty_(isatty(STDERR_FILENO) != 0) {}

Progress::~Progress() { finish(); }

void Progress::step(const std::string& detail) {
  ++done_;
  if (log_level() < LogLevel::kInfo) return;
  if (tty_) {
    std::fprintf(stderr, "\r%s: %s %zu/%zu %s\033[K", g_prefix.c_str(),
                 label_.c_str(), done_, total_, detail.c_str());
    std::fflush(stderr);
  } else if (done_ % plain_every_ == 0 || done_ == total_) {
    std::fprintf(stderr, "%s: %s %zu/%zu %s\n", g_prefix.c_str(),
                 label_.c_str(), done_, total_, detail.c_str());
  }
}

void Progress::finish() {
  if (finished_) return;
  finished_ = true;
  if (tty_ && done_ > 0 && log_level() >= LogLevel::kInfo)
    std::fprintf(stderr, "\n");
}

}  // namespace ts
