// events.json (io/path_events_json.h): round trip of every event type,
// null point ids, and the reader's errors naming the key.

#include "io/path_events_json.h"

#include <gtest/gtest.h>

#include <sstream>

#include "core/error.h"

namespace ts {
namespace {

PathEvents sample_events() {
  PathEvents ev;
  ev.provenance = "path-advect test";
  double t = 2.0;
  int k = 0;
  for (PathEventType type :
       {PathEventType::kRouteBranch, PathEventType::kWallRetreat,
        PathEventType::kEntersUnknown, PathEventType::kWedgeStop,
        PathEventType::kTrisectorDock, PathEventType::kBlocked,
        PathEventType::kEnd}) {
    PathEvent e;
    e.type = type;
    e.time = t;
    t += 0.1 + 1.0 / 3.0;
    e.position = Eigen::Vector2d(0.1 * k + 1.0 / 7.0, -2.0 / 3.0);
    e.target = Eigen::Vector2d(1e-17, 12345.678901234567);
    e.point = k % 2 ? k : -1;
    e.detail = k == 0 ? "" : "detail \"quoted\" " + std::to_string(k);
    ev.events.push_back(e);
    ++k;
  }
  return ev;
}

std::string text_of(const PathEvents& ev) {
  std::ostringstream out;
  write_path_events_json(out, ev);
  return out.str();
}

PathEvents parse(const std::string& text) {
  std::istringstream in(text);
  return read_path_events_json(in, "events.json");
}

std::string error_of(const std::string& text) {
  try {
    parse(text);
  } catch (const Error& e) {
    EXPECT_EQ(e.file(), "events.json");
    return e.what();
  }
  return "no error";
}

TEST(PathEventsJson, RoundTripsExactly) {
  const PathEvents ev = sample_events();
  const std::string text = text_of(ev);
  EXPECT_NE(text.find("\"format\": \"tensorscan-path-events\""),
            std::string::npos);
  const PathEvents back = parse(text);
  EXPECT_EQ(back.provenance, ev.provenance);
  ASSERT_EQ(back.events.size(), ev.events.size());
  for (std::size_t k = 0; k < ev.events.size(); ++k) {
    EXPECT_EQ(back.events[k].type, ev.events[k].type);
    EXPECT_EQ(back.events[k].time, ev.events[k].time);  // bit for bit
    EXPECT_EQ(back.events[k].position, ev.events[k].position);
    EXPECT_EQ(back.events[k].target, ev.events[k].target);
    EXPECT_EQ(back.events[k].point, ev.events[k].point);
    EXPECT_EQ(back.events[k].detail, ev.events[k].detail);
  }
  EXPECT_EQ(text_of(back), text);
  PathEvents empty;
  EXPECT_TRUE(parse(text_of(empty)).events.empty());
  EXPECT_EQ(parse(text_of(empty)).provenance, "");
}

TEST(PathEventsJson, ReaderNamesWhatIsWrong) {
  const std::string good = text_of(sample_events());
  auto replaced = [&](const std::string& from, const std::string& to) {
    std::string t = good;
    const std::size_t at = t.find(from);
    EXPECT_NE(at, std::string::npos) << from;
    return t.replace(at, from.size(), to);
  };
  EXPECT_NE(error_of("[1, 2]").find("JSON object"), std::string::npos);
  EXPECT_NE(error_of("{").find("not valid JSON"), std::string::npos);
  EXPECT_NE(error_of(replaced("tensorscan-path-events", "tensorscan-route"))
                .find("not a path events file"),
            std::string::npos);
  EXPECT_NE(
      error_of(replaced("\"version\": 1", "\"version\": 2")).find("version"),
      std::string::npos);
  EXPECT_NE(error_of(replaced("\"wedge_stop\"", "\"wedge\""))
                .find("events[3].type: unknown event type 'wedge'"),
            std::string::npos);
  EXPECT_NE(error_of(replaced("\"detail\":\"\"", "\"details\":\"\""))
                .find("unknown key 'events[0].details'"),
            std::string::npos);
  EXPECT_NE(error_of(replaced("\"time\":2.0,", "")).find("'events[0].time'"),
            std::string::npos);
  EXPECT_NE(error_of(replaced("\"point\":1,", "\"point\":-3,"))
                .find("events[1].point"),
            std::string::npos);
  EXPECT_NE(
      error_of(replaced("\"time\":2.0,", "\"time\":99.0,")).find("time order"),
      std::string::npos);
  PathEvents bad = sample_events();
  bad.events[2].position.x() = NAN;
  EXPECT_THROW(text_of(bad), Error);
}

}  // namespace
}  // namespace ts
