#include "output/progress.h"

#include <gtest/gtest.h>

#include <cstdio>
#include <stdexcept>
#include <string>

namespace unfurl {
namespace {

// a stream whose text the test reads back, and a clock the test moves
struct Capture {
  std::FILE* file = std::tmpfile();
  double now = 100.0;
  ~Capture() { std::fclose(file); }
  Progress::Clock clock() {
    return [this] { return now; };
  }
  std::string text() {
    std::fflush(file);
    std::rewind(file);
    std::string out;
    char buffer[512];
    std::size_t n;
    while ((n = std::fread(buffer, 1, sizeof buffer, file)) > 0) out.append(buffer, n);
    return out;
  }
};

TEST(ProgressTest, PlainLinesEveryFiveSecondsAndAClosingLine) {
  Capture c;
  {
    Progress p("out/six_bar", 10, ProgressMode::kLines, c.file, c.clock());
    for (int i = 0; i < 10; ++i) {
      c.now += 2.0;  // 0.5 frames/s
      p.FrameDone();
    }
  }
  // a line once 5 s have passed, then every 5 s (frames 3, 6, 9 at t = 6, 12, 18), then the close
  EXPECT_EQ(c.text(),
            "out/six_bar: 3/10 frames (30 %), 0.50 frames/s, 0:14 left\n"
            "out/six_bar: 6/10 frames (60 %), 0.50 frames/s, 0:08 left\n"
            "out/six_bar: 9/10 frames (90 %), 0.50 frames/s, 0:02 left\n"
            "out/six_bar: 10/10 frames in 0:20 (0.50 frames/s)\n");
}

TEST(ProgressTest, SkippedFramesCountButDoNotInflateTheRate) {
  Capture c;
  Progress p("r", 4, ProgressMode::kLines, c.file, c.clock());
  p.FrameDone(true);
  p.FrameDone(true);
  c.now += 10;
  p.FrameDone();
  c.now += 10;
  p.FrameDone();
  p.Finish();
  p.Finish();  // once only
  const std::string text = c.text();
  EXPECT_NE(text.find("r: 4/4 frames in 0:20 (0.10 frames/s, 2 already done)\n"), std::string::npos) << text;
  EXPECT_EQ(text.find("frames in", text.find("frames in") + 1), std::string::npos) << text;
}

TEST(ProgressTest, TerminalRedrawsOneLineInPlace) {
  Capture c;
  {
    Progress p("x", 4, ProgressMode::kTerminal, c.file, c.clock());
    for (int i = 0; i < 4; ++i) {
      c.now += 1.0;
      p.FrameDone();
    }
  }
  const std::string text = c.text();
  EXPECT_EQ(text.find('\n'), text.size() - 1) << text;  // one line, ended at the close
  EXPECT_NE(text.find("\rx [#######.....................] 1/4 frames, 1.00 frames/s, 0:03 left\033[K"), std::string::npos)
      << text;
  EXPECT_NE(text.find("\rx [############################] 4/4 frames, 1.00 frames/s\033[K\n"), std::string::npos) << text;
}

// A run that fails ends with its error: no closing line when the destructor runs while unwinding.
TEST(ProgressTest, NoClosingLineWhenUnwinding) {
  Capture c;
  try {
    Progress p("u", 5, ProgressMode::kLines, c.file, c.clock());
    p.FrameDone();
    throw std::runtime_error("disk full");
  } catch (const std::runtime_error&) {
  }
  EXPECT_EQ(c.text(), "");
}

TEST(ProgressTest, QuietSaysNothing) {
  Capture c;
  {
    Progress p("q", 3, ProgressMode::kQuiet, c.file, c.clock());
    p.FrameDone();
    p.FrameDone();
  }
  EXPECT_EQ(c.text(), "");
}

TEST(ProgressTest, AutoOnAFileIsPlainLines) {
  Capture c;
  {
    Progress p("a", 1, ProgressMode::kAuto, c.file, c.clock());
    p.FrameDone();
  }
  EXPECT_EQ(c.text().find('\r'), std::string::npos);
  EXPECT_NE(c.text().find("a: 1/1 frame in 0:00"), std::string::npos) << c.text();
}

TEST(ProgressTest, Durations) {
  EXPECT_EQ(Progress::Duration(0), "0:00");
  EXPECT_EQ(Progress::Duration(65.4), "1:05");
  EXPECT_EQ(Progress::Duration(3725), "1:02:05");
}

}  // namespace
}  // namespace unfurl
