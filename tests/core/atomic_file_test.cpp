// Files users care about: written atomically, never in place of something that is not a file;
// read only from regular files.
#include <gtest/gtest.h>
#include <sys/stat.h>
#include <unistd.h>

#include <filesystem>
#include <fstream>
#include <string>

#include "detector/atomic_file.h"
#include "detector/errors.h"

namespace fj::core {
namespace {

namespace fs = std::filesystem;

class AtomicFile : public ::testing::Test {
 protected:
  void SetUp() override {
    dir_ = fs::temp_directory_path() /
           ("fj_atomic_" + std::to_string(::getpid()) + "_" +
            ::testing::UnitTest::GetInstance()->current_test_info()->name());
    fs::remove_all(dir_);
    fs::create_directories(dir_);
  }
  void TearDown() override { fs::remove_all(dir_); }
  static std::string contents(const fs::path& p) {
    std::ifstream in(p);
    return {std::istreambuf_iterator<char>(in), {}};
  }
  // The message of the Error that `f` throws, or "" (a test failure) when it throws none.
  template <class F>
  static std::string errorOf(F f) {
    try {
      f();
    } catch (const Error& e) {
      return e.what();
    }
    ADD_FAILURE() << "no error";
    return "";
  }
  fs::path dir_;
};

TEST_F(AtomicFile, ReplacesTheFileAndLeavesNoTemporaryBehind) {
  const fs::path p = dir_ / "out.json";
  writeFileAtomically(p, "old");
  writeFileAtomically(p, "new");
  EXPECT_EQ(contents(p), "new");
  EXPECT_EQ(std::distance(fs::directory_iterator(dir_), fs::directory_iterator()), 1);
}

TEST_F(AtomicFile, ReplacesASymbolicLinkNotTheFileItNames) {
  // A link planted where the output goes must not redirect the write to another file.
  writeFileAtomically(dir_ / "victim.txt", "important");
  fs::create_symlink("victim.txt", dir_ / "out.json");
  writeFileAtomically(dir_ / "out.json", "new");
  EXPECT_FALSE(fs::is_symlink(fs::symlink_status(dir_ / "out.json")));
  EXPECT_EQ(contents(dir_ / "out.json"), "new");
  EXPECT_EQ(contents(dir_ / "victim.txt"), "important");
}

TEST_F(AtomicFile, TheReplacedFileKeepsItsPermissions) {
  const fs::path p = dir_ / "private.json";
  writeFileAtomically(p, "old");
  fs::permissions(p, fs::perms::owner_read | fs::perms::owner_write);
  writeFileAtomically(p, "new");
  EXPECT_EQ(fs::status(p).permissions() & fs::perms::mask,
            fs::perms::owner_read | fs::perms::owner_write);
}

TEST_F(AtomicFile, RefusesToReplaceAPipeOrAFolder) {
  const fs::path fifo = dir_ / "pipe.json";
  ASSERT_EQ(::mkfifo(fifo.c_str(), 0644), 0);
  EXPECT_NE(errorOf([&] { writeFileAtomically(fifo, "x"); }).find("not a regular file"),
            std::string::npos);
  EXPECT_TRUE(fs::is_fifo(fs::status(fifo)));              // still the pipe
  fs::create_symlink("pipe.json", dir_ / "to_pipe.json");  // also through a link (/dev/stdout)
  EXPECT_NE(
      errorOf([&] { writeFileAtomically(dir_ / "to_pipe.json", "x"); }).find("not a regular file"),
      std::string::npos);
  EXPECT_TRUE(fs::is_symlink(fs::symlink_status(dir_ / "to_pipe.json")));
  fs::create_directories(dir_ / "folder");
  EXPECT_NE(errorOf([&] { writeFileAtomically(dir_ / "folder", "x"); }).find("is a folder"),
            std::string::npos);
  EXPECT_NE(errorOf([&] { writeFileAtomically("", "x"); }).find("no file name"), std::string::npos);
}

TEST_F(AtomicFile, ReadsOnlyRegularFiles) {
  const fs::path fifo = dir_ / "in.png";
  ASSERT_EQ(::mkfifo(fifo.c_str(), 0644), 0);
  // A pipe with no writer would block the reader for ever; it is refused at once.
  EXPECT_NE(errorOf([&] { readFile(fifo); }).find("not a regular file"), std::string::npos);
  EXPECT_NE(errorOf([&] { readFile("/dev/zero"); }).find("not a regular file"), std::string::npos);
  writeFileAtomically(dir_ / "a.txt", "abc");
  EXPECT_EQ(readFile(dir_ / "a.txt"), "abc");
}

TEST(NestingDepth, DeepBracketsAreRefusedBeforeParsing) {
  const std::string deep = std::string(200, '[') + std::string(200, ']');
  try {
    checkNestingDepth(deep, ErrorCode::InvalidLabels, "deep.json");
    ADD_FAILURE() << "accepted";
  } catch (const Error& e) {
    EXPECT_EQ(e.code(), ErrorCode::InvalidLabels);
    EXPECT_NE(std::string(e.what()).find("deep.json"), std::string::npos);
    EXPECT_NE(std::string(e.what()).find("deeper than 100"), std::string::npos);
  }
  EXPECT_NO_THROW(checkNestingDepth(std::string(50, '{') + std::string(50, '}'),
                                    ErrorCode::InvalidLabels, "ok.json"));
  // Brackets inside strings (file names, notes) do not count.
  EXPECT_NO_THROW(checkNestingDepth("{\"note\": \"" + std::string(300, '[') + "\\\"\"}",
                                    ErrorCode::InvalidLabels, "notes.json"));
}

TEST(IntegerRange, IntegersBeyond32BitsAreRefusedWithTheirLine) {
  // OpenCV's reader keeps 32 bits and wraps the rest: 4294968320 (2^32 + 1024) reads as 1024.
  auto refusal = [](const std::string& text) -> std::string {
    try {
      checkIntegerRange(text, ErrorCode::InvalidCalibration, "calib.yaml");
    } catch (const Error& e) {
      EXPECT_EQ(e.code(), ErrorCode::InvalidCalibration);
      return e.what();
    }
    return "";
  };
  const std::string m =
      refusal("%YAML:1.0\n---\nformat_version: 1\nleft_image_width: 4294968320\n");
  EXPECT_NE(m.find("calib.yaml"), std::string::npos) << m;
  EXPECT_NE(m.find("line 4"), std::string::npos) << m;
  EXPECT_NE(m.find("4294968320"), std::string::npos) << m;
  EXPECT_NE(refusal("a: 2147483648\n"), "");
  EXPECT_NE(refusal("a: -2147483649\n"), "");
  EXPECT_NE(refusal("data: [ 1, 99999999999, 2 ]\n"), "");
  EXPECT_NE(refusal("{\"rows\": 4, \"cols\": 12345678901}"), "");
  // The 32-bit range itself, reals, quoted text, comments, dates and list dashes pass.
  EXPECT_EQ(refusal("a: 2147483647\nb: -2147483648\nc: +0000000000012\n"), "");
  EXPECT_EQ(refusal("a: 4294968320.\nb: 1e12\nc: 12345678901.5\n"), "");
  EXPECT_EQ(refusal("name: \"12345678901\"\nother: '99999999999'\n"), "");
  EXPECT_EQ(refusal("a: 1 # 99999999999\n# 99999999999\n"), "");
  EXPECT_EQ(refusal("date: 2026-12-15\nlist:\n  - 5\n  - -7\n"), "");
}

}  // namespace
}  // namespace fj::core
