#include "sim/run_log.h"

#include <gtest/gtest.h>
#include <signal.h>
#include <sys/wait.h>
#include <unistd.h>

#include <sstream>
#include <vector>

#include "sim/frame_io.h"
#include "tests/test_support.h"

namespace mjr {
namespace {

TEST(RunLogTest, WritesOneJsonObjectPerLine) {
  testing::TempDir dir;
  {
    RunLog log(dir / "log.jsonl");
    log.Write({{"type", "pose"}, {"x", 1.5}});
    log.Write({{"text", "a\nb"}});  // newlines inside strings are escaped
    EXPECT_EQ(log.lines(), 2u);
    // Under its final name only when finished.
    EXPECT_FALSE(std::filesystem::exists(dir / "log.jsonl"));
    EXPECT_TRUE(std::filesystem::exists(dir / "log.jsonl.partial"));
    log.Finish();
  }
  EXPECT_EQ(testing::ReadFile(dir / "log.jsonl"),
            "{\"type\":\"pose\",\"x\":1.5}\n{\"text\":\"a\\nb\"}\n");
  EXPECT_FALSE(std::filesystem::exists(dir / "log.jsonl.partial"));
}

TEST(RunLogTest, ALogDestroyedUnfinishedLeavesNothingAndKeepsAnOlderLog) {
  testing::TempDir dir;
  {
    RunLog first(dir / "log.jsonl");
    first.Write({{"run", 1}});
    first.Finish();
  }
  {
    RunLog second(dir / "log.jsonl");  // a run that then fails with an error
    second.Write({{"run", 2}});
  }
  EXPECT_EQ(testing::ReadFile(dir / "log.jsonl"), "{\"run\":1}\n");
  EXPECT_FALSE(std::filesystem::exists(dir / "log.jsonl.partial"));
}

TEST(RunLogTest, KillNineLeavesOnlyWholeLines) {
  testing::TempDir dir;
  const auto file = dir / "log.jsonl.partial";  // a killed run's log keeps this name
  const pid_t child = ::fork();
  ASSERT_GE(child, 0);
  if (child == 0) {
    RunLog log(dir / "log.jsonl");
    const std::string pad(3000, 'x');  // lines that often cross a page boundary
    // Bounded (about 60 MB) in case the parent never kills it.
    for (long i = 0; i < 20000; ++i) log.Write({{"i", i}, {"pad", pad}});
    log.Finish();
    ::_exit(0);
  }
  // Let it write a while, then kill it without warning.
  // (Poll the size only: reading a file that grows as fast as it is read never ends.)
  std::error_code ec;
  while (!std::filesystem::exists(file, ec) || std::filesystem::file_size(file, ec) < 2'000'000) {
    ::usleep(1000);
  }
  ::kill(child, SIGKILL);
  int status = 0;
  ::waitpid(child, &status, 0);
  const std::string text = testing::ReadFile(file);
  ASSERT_FALSE(text.empty());
  EXPECT_FALSE(std::filesystem::exists(dir / "log.jsonl"));
  // Whole lines only; the last may lack its newline (Finish() never ran).
  std::istringstream in(text);
  std::string line;
  long expected = 0;
  while (std::getline(in, line)) {
    const auto j = nlohmann::json::parse(line);  // throws on a torn line
    EXPECT_EQ(j["i"].get<long>(), expected++);
  }
  EXPECT_GT(expected, 100);
}

TEST(RunLogTest, NoLineCrossesAPageAndPaddingKeepsLinesValid) {
  testing::TempDir dir;
  const auto file = dir / "log.jsonl";
  size_t lines = 0;
  std::vector<std::pair<size_t, size_t>> writes;  // [begin, end) of each write
  {
    RunLog log(file);
    for (int i = 0; i < 200; ++i) {
      const size_t begin = log.bytes();
      log.Write({{"i", i}, {"pad", std::string(37 * i % 1500, 'y')}});
      writes.emplace_back(begin, log.bytes());
    }
    lines = log.lines();
    log.Finish();
  }
  const std::string text = testing::ReadFile(file);
  EXPECT_EQ(text.back(), '\n');  // closed normally: the final newline is there
  const size_t page = RunLog::kPageBytes;
  int padded = 0;
  for (const auto& [begin, end] : writes) {
    if (begin / page == (end - 1) / page) continue;  // inside one page
    // Otherwise only padding lies before the page boundary, and the rest fits the next page.
    ++padded;
    const size_t boundary = (begin / page + 1) * page;
    EXPECT_EQ((end - 1) / page, begin / page + 1);
    EXPECT_EQ(text.substr(begin, boundary - begin), std::string(boundary - begin, ' '));
  }
  EXPECT_GT(padded, 20);  // the lines really did reach many page ends
  std::istringstream in(text);
  std::string line;
  int i = 0;
  while (std::getline(in, line)) EXPECT_EQ(nlohmann::json::parse(line)["i"].get<int>(), i++);
  EXPECT_EQ(static_cast<size_t>(i), lines);
}

TEST(RunLogTest, UnwritablePathThrowsNamingIt) {
  try {
    RunLog log("/nonexistent_dir_for_test/log.jsonl");
    FAIL();
  } catch (const OutputError& e) {
    EXPECT_NE(std::string(e.what()).find("/nonexistent_dir_for_test/log.jsonl.partial"),
              std::string::npos);
  }
}

TEST(RunLogTest, RoundToGivesShortDecimals) {
  EXPECT_EQ(nlohmann::json(RoundTo(0.30000000000000004, 1e-4)).dump(), "0.3");
  EXPECT_EQ(nlohmann::json(RoundTo(-0.00001, 1e-4)).dump(), "0.0");
  EXPECT_EQ(RoundTo(1.23456, 1e-4), 1.2346);
}

}  // namespace
}  // namespace mjr
