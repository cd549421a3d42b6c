// The progress line: on a terminal it moves at every planning call of a running episode; in a
// log it is one plain line per finished episode, with no carriage returns (issue 17).
#include "sim/experiment/progress.h"

#include <gtest/gtest.h>

#include <chrono>
#include <cstdio>
#include <string>
#include <thread>

namespace ropras3::sim::experiment {
namespace {

std::string contents(std::FILE* f) {
  std::fflush(f);
  std::rewind(f);
  std::string out;
  char buf[4096];
  for (std::size_t n; (n = std::fread(buf, 1, sizeof buf, f)) > 0;) out.append(buf, n);
  return out;
}

TEST(Progress, OnATerminalMovesAtEveryPlanningCall) {
  std::FILE* f = std::tmpfile();
  ASSERT_NE(f, nullptr);
  Progress p(1, 0, f, /*tty=*/true);
  std::this_thread::sleep_for(std::chrono::milliseconds(120));  // past the redraw limit
  p.planned(0, 3, 20);
  const std::string mid = contents(f);
  EXPECT_NE(mid.find("\r[........................] 0/1 episodes  running…"), std::string::npos)
      << mid;
  EXPECT_NE(mid.find("(episode 0: 3 plans, 20 steps)"), std::string::npos) << mid;
  p.episode_done(0, true, 10);
  p.finish();
  const std::string end = contents(f);
  EXPECT_NE(end.find("1/1 episodes  success 100% of 1"), std::string::npos) << end;
  std::fclose(f);
}

TEST(Progress, InALogOneLinePerEpisodeAndNoCarriageReturns) {
  std::FILE* f = std::tmpfile();
  ASSERT_NE(f, nullptr);
  Progress p(2, 0, f, /*tty=*/false);
  for (int i = 1; i <= 50; ++i) {
    p.planned(0, i, 10 * i);
    p.planned(1, i, 10 * i);
  }
  EXPECT_EQ(contents(f), "");  // nothing per planning call
  p.episode_done(0, true, 10);
  p.episode_done(1, false, -5);
  p.finish();
  const std::string log = contents(f);
  EXPECT_EQ(log.find('\r'), std::string::npos) << log;
  EXPECT_EQ(log.find("plans"), std::string::npos) << log;
  int lines = 0;
  for (char c : log) lines += c == '\n';
  EXPECT_EQ(lines, 2) << log;
  EXPECT_NE(log.find("2/2 episodes  success 50% of 2"), std::string::npos) << log;
  std::fclose(f);
}

}  // namespace
}  // namespace ropras3::sim::experiment
