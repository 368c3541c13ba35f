// Tests for common/file_io.cc: files staged under temporary names, flushed and renamed,
// so that a failure leaves neither a partial file nor a temporary behind.

#include "common/file_io.h"

#include <gtest/gtest.h>
#include <signal.h>
#include <fcntl.h>
#include <sys/resource.h>
#include <sys/stat.h>
#include <unistd.h>

#include <fstream>

#include "tests/test_support.h"

namespace mjr {
namespace {

namespace fs = std::filesystem;

// The names in `dir`, sorted.
std::vector<std::string> Names(const fs::path& dir) {
  std::vector<std::string> out;
  for (const auto& e : fs::directory_iterator(dir)) out.push_back(e.path().filename().string());
  std::sort(out.begin(), out.end());
  return out;
}

// The message of the OutputError that `write` throws, or "no error".
template <typename F>
std::string OutputErrorOf(F&& write) {
  try {
    write();
  } catch (const OutputError& e) {
    return e.what();
  }
  return "no error";
}

TEST(FileIoTest, AtomicWritesGiveTheBytesAndLeaveNoTemporary) {
  testing::TempDir tmp;
  const std::string bytes("a\0b\nc", 5);
  WriteFileAtomic(tmp / "deep/er/f.bin", bytes);
  EXPECT_EQ(testing::ReadFile(tmp / "deep/er/f.bin"), bytes);
  WriteFileAtomic(tmp / "deep/er/f.bin", "new");  // replaces
  EXPECT_EQ(testing::ReadFile(tmp / "deep/er/f.bin"), "new");
  EXPECT_EQ(Names(tmp / "deep/er"), std::vector<std::string>{"f.bin"});
  EXPECT_EQ(TemporaryNameFor(tmp / "x/f.bin"),
            tmp / "x" / (".f.bin.tmp." + std::to_string(::getpid())));
}

TEST(FileIoTest, AFailedWriteNamesTheFileAndLeavesWhatWasThere) {
  testing::TempDir tmp;
  WriteFileAtomic(tmp / "file", "x");
  EXPECT_EQ(OutputErrorOf([&] { WriteFileAtomic(tmp / "file" / "g.txt", "y"); }),
            (tmp / "file" / "g.txt").string() + ": cannot write (Not a directory)");

  // A file size limit of 10 bytes: a 100-byte write fails as a full disk would, and the
  // earlier 3-byte file under the final name is left whole.
  WriteFileAtomic(tmp / "limited.txt", "old");
  rlimit old{};
  ASSERT_EQ(::getrlimit(RLIMIT_FSIZE, &old), 0);
  const auto previous = ::signal(SIGXFSZ, SIG_IGN);
  rlimit small = old;
  small.rlim_cur = 10;
  ASSERT_EQ(::setrlimit(RLIMIT_FSIZE, &small), 0);
  const std::string message =
      OutputErrorOf([&] { WriteFileAtomic(tmp / "limited.txt", std::string(100, 'z')); });
  ::setrlimit(RLIMIT_FSIZE, &old);
  ::signal(SIGXFSZ, previous);
  EXPECT_EQ(message, (tmp / "limited.txt").string() + ": cannot write (File too large)");
  EXPECT_EQ(testing::ReadFile(tmp / "limited.txt"), "old");
  EXPECT_EQ(Names(tmp.path()), (std::vector<std::string>{"file", "limited.txt"}));
}

TEST(FileIoTest, AFileSetIsAllOrNothing) {
  testing::TempDir tmp;
  {
    AtomicFileSet set(tmp / "set");
    fs::create_directory(tmp / "set" / "sub");
    set.AddText("a.txt", "A");
    set.AddText("sub/b.txt", "B");
    EXPECT_FALSE(fs::exists(tmp / "set" / "a.txt"));  // staged only
    set.Commit();
  }
  EXPECT_EQ(testing::ReadFile(tmp / "set" / "a.txt"), "A");
  EXPECT_EQ(testing::ReadFile(tmp / "set" / "sub" / "b.txt"), "B");
  EXPECT_EQ(Names(tmp / "set"), (std::vector<std::string>{"a.txt", "sub"}));

  // The second file's folder is missing: the first is not moved into place, its temporary
  // goes, and so does the folder the set created.
  const std::string message = OutputErrorOf([&] {
    AtomicFileSet set(tmp / "other");
    set.AddText("a.txt", "A");
    set.AddText("missing/b.txt", "B");
  });
  EXPECT_EQ(message, (tmp / "other" / "missing" / "b.txt").string() +
                         ": cannot write (No such file or directory)");
  EXPECT_FALSE(fs::exists(tmp / "other"));

  // A rename that fails (the final name is a folder that is not empty) names the file and
  // moves nothing; the earlier files of the set stay staged no more. (Found by
  // sweep_results_fuzz: the message was built from an entry Abort() had freed.)
  fs::create_directories(tmp / "set" / "busy" / "inside");
  const std::string busy = OutputErrorOf([&] {
    AtomicFileSet set(tmp / "set");
    set.AddText("c.txt", "C");
    set.AddText("busy", "B");
    set.Commit();
  });
  EXPECT_EQ(busy.rfind((tmp / "set" / "busy").string() + ": cannot move into place (", 0), 0u)
      << busy;
  EXPECT_TRUE(fs::is_directory(tmp / "set" / "busy" / "inside"));
  fs::remove_all(tmp / "set" / "busy");
  EXPECT_EQ(testing::ReadFile(tmp / "set" / "c.txt"), "C");  // moved before the failure
  fs::remove(tmp / "set" / "c.txt");

  // A set never committed leaves nothing.
  { AtomicFileSet(tmp / "set").AddText("c.txt", "C"); }
  EXPECT_EQ(Names(tmp / "set"), (std::vector<std::string>{"a.txt", "sub"}));
  EXPECT_EQ(OutputErrorOf([&] { AtomicFileSet set(tmp / "set" / "a.txt"); }),
            (tmp / "set" / "a.txt").string() + ": exists and is not a directory");
}

TEST(FileIoTest, OnlyTheTemporariesOfDeadProcessesAreRemoved) {
  testing::TempDir tmp;
  fs::create_directory(tmp / "sub");
  // 999999999 is above every Linux pid_max (at most 2^22), so no process has it.
  for (const char* name : {".a.png.tmp.999999999", "sub/.b.json.tmp.999999999", ".c.tmp.12x",
                           "d.tmp.999999999", ".e.tmp."}) {
    WriteFileAtomic(tmp / name, "t");
  }
  const std::string mine = ".f.txt.tmp." + std::to_string(::getpid());
  const std::string parent = ".g.txt.tmp." + std::to_string(::getppid());
  WriteFileAtomic(tmp / mine, "t");
  WriteFileAtomic(tmp / parent, "t");
  // The parent's pid on a file last written in 2001, before the parent started: that
  // writer was another process whose pid the parent now has (pids are reused).
  const std::string reused = ".h.txt.tmp." + std::to_string(::getppid());
  WriteFileAtomic(tmp / reused, "t");
  const timespec times[2] = {{1000000000, 0}, {1000000000, 0}};
  ASSERT_EQ(::utimensat(AT_FDCWD, (tmp / reused).c_str(), times, 0), 0);
  EXPECT_EQ(RemoveStaleTemporaries(tmp.path(), false), 2);
  EXPECT_TRUE(fs::exists(tmp / "sub/.b.json.tmp.999999999"));
  EXPECT_EQ(RemoveStaleTemporaries(tmp.path(), true), 1);
  EXPECT_EQ(Names(tmp.path()), (std::vector<std::string>{".c.tmp.12x", ".e.tmp.", mine, parent,
                                                         "d.tmp.999999999", "sub"}));
  EXPECT_EQ(RemoveStaleTemporaries(tmp / "no_such_folder", true), 0);
}

TEST(FileIoTest, ReadErrorsSayWhy) {
  testing::TempDir tmp;
  std::string why;
  EXPECT_FALSE(TryReadFile(tmp / "missing", &why).has_value());
  EXPECT_EQ(why, "no such file");
  EXPECT_FALSE(TryReadFile(tmp.path(), &why).has_value());
  EXPECT_EQ(why, "is a folder, not a file");
  WriteFileAtomic(tmp / "f", std::string("x\0y", 3));
  EXPECT_EQ(TryReadFile(tmp / "f", &why), std::string("x\0y", 3));
  EXPECT_EQ(ReadFileBytes(tmp / "f"), std::string("x\0y", 3));
  try {
    ReadFileBytes(tmp / "missing");
    ADD_FAILURE() << "read a missing file";
  } catch (const std::runtime_error& e) {
    EXPECT_NE(std::string(e.what()).find((tmp / "missing").string()), std::string::npos);
    EXPECT_NE(std::string(e.what()).find("no such file"), std::string::npos) << e.what();
  }
}

}  // namespace
}  // namespace mjr
