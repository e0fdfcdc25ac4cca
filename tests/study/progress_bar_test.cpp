// tma-study's progress (tools/tma-study/progress_bar.hpp): plain lines off a terminal, one
// redrawn line on it.
#include <gtest/gtest.h>

#include <sstream>

#include "progress_bar.hpp"

namespace tma::study {
namespace {

int count(const std::string& s, const std::string& what) {
  int n = 0;
  for (std::size_t p = s.find(what); p != std::string::npos; p = s.find(what, p + 1)) ++n;
  return n;
}

TEST(ProgressBar, PlainLinesAtTheStartEachQuarterAndTheEnd) {
  std::ostringstream out;
  ProgressBar bar(out, false, 2);
  bar.begin_window(1, "quiet 1", 3, 100);
  for (int k = 0; k < 100; ++k) bar.step({k, 2, 4, 1.0, 0, 0});
  bar.end_window("3 flights");
  const std::string s = out.str();
  EXPECT_EQ(count(s, "\n"), 6) << s;  // start, 4 quarters, end
  EXPECT_EQ(count(s, "\r"), 0);
  EXPECT_NE(s.find("window 1/2 quiet 1: 3 flights, up to 100 steps"), std::string::npos) << s;
  EXPECT_NE(s.find("step  100/100"), std::string::npos) << s;
  EXPECT_NE(s.find("done in"), std::string::npos) << s;
}

TEST(ProgressBar, ATerminalRedrawsOneLine) {
  std::ostringstream out;
  ProgressBar bar(out, true, 1);
  bar.begin_window(1, "busy 1", 5, 10);
  for (int k = 0; k < 10; ++k) bar.step({k, 5, 4, 1.0, 0, 0});
  bar.end_window("done");
  EXPECT_EQ(count(out.str(), "\r"), 11);
  EXPECT_EQ(count(out.str(), "\n"), 1);
  EXPECT_EQ(ProgressBar::bar(0.5, 10), "[#####-----]");
  EXPECT_EQ(ProgressBar::bar(1.5, 4), "[####]");
}

} // namespace
} // namespace tma::study
