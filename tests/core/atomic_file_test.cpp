#include "skitter/core/atomic_file.hpp"

#include <gtest/gtest.h>
#include <sys/resource.h>

#include <csignal>
#include <filesystem>
#include <fstream>
#include <sstream>
#include <string>

#include "process_runner.hpp"

namespace skitter::core {
namespace {

namespace fs = std::filesystem;

std::string read_all(const fs::path& path) {
  std::ifstream in(path, std::ios::binary);
  std::stringstream ss;
  ss << in.rdbuf();
  return ss.str();
}

// A fresh, empty folder, so a leftover temporary file shows up.
fs::path empty_folder(const std::string& name) {
  const fs::path dir = skitter::testing::temp_path(name);
  fs::create_directories(dir);
  return dir;
}

std::size_t entries(const fs::path& dir) {
  return static_cast<std::size_t>(std::distance(fs::directory_iterator(dir), {}));
}

std::string write_error(const fs::path& path, const std::string& bytes) {
  try {
    write_file_atomically(path, bytes);
  } catch (const WriteError& e) {
    return e.what();
  }
  return "";
}

TEST(AtomicFile, WritesAndReplacesWholeFiles) {
  const fs::path dir = empty_folder("atomic");
  const fs::path file = dir / "out.txt";
  write_file_atomically(file, std::string("first"));
  EXPECT_EQ(read_all(file), "first");
  AtomicFile f(file);
  f.stream() << "second " << 2;
  EXPECT_EQ(read_all(file), "first") << "the target changes only at commit";
  f.commit();
  EXPECT_EQ(read_all(file), "second 2");
  EXPECT_EQ(entries(dir), 1u);
  fs::remove_all(dir);
}

TEST(AtomicFile, UncommittedLeavesTheOldFileAndNoTemporary) {
  const fs::path dir = empty_folder("atomic_uncommitted");
  const fs::path file = dir / "out.txt";
  write_file_atomically(file, std::string("old"));
  {
    AtomicFile f(file);
    f.stream() << "half";
  }
  EXPECT_EQ(read_all(file), "old");
  EXPECT_EQ(entries(dir), 1u);
  fs::remove_all(dir);
}

TEST(AtomicFile, FailuresSayCannotWriteFileAndWhy) {
  EXPECT_EQ(write_error("/nonexistent-dir/out.txt", "x"),
            "cannot write /nonexistent-dir/out.txt: No such file or directory");
  // A device is written in place (renaming over it would replace it), and its failure reported.
  EXPECT_EQ(write_error("/dev/full", "x"), "cannot write /dev/full: No space left on device");
}

TEST(AtomicFile, WriteFailureLeavesTheOldFileUntouched) {
  const fs::path dir = empty_folder("atomic_limit");
  const fs::path file = dir / "out.bin";
  write_file_atomically(file, std::string("old"));
  // A file-size limit makes the write fail part-way, with EFBIG once SIGXFSZ is ignored.
  rlimit saved{};
  ASSERT_EQ(getrlimit(RLIMIT_FSIZE, &saved), 0);
  const auto old_handler = std::signal(SIGXFSZ, SIG_IGN);
  rlimit limited = saved;
  limited.rlim_cur = 100000;
  ASSERT_EQ(setrlimit(RLIMIT_FSIZE, &limited), 0);
  const std::string message = write_error(file, std::string(300000, 'x'));
  setrlimit(RLIMIT_FSIZE, &saved);
  std::signal(SIGXFSZ, old_handler);
  EXPECT_EQ(message, "cannot write " + file.string() + ": File too large");
  EXPECT_EQ(read_all(file), "old");
  EXPECT_EQ(entries(dir), 1u) << "no temporary file left behind";
  fs::remove_all(dir);
}

TEST(AtomicFileWriter, WritesFileAfterFileKeepingModesAndFollowingLinks) {
  const fs::path dir = empty_folder("atomic_writer");
  const fs::path file = dir / "a.bin", real = dir / "real.bin", link = dir / "link.bin";
  AtomicFileWriter writer;
  writer.write(file.string(), std::string("one"));
  fs::permissions(file, fs::perms::owner_read | fs::perms::owner_write);
  writer.write(file.string(), std::string("two"));
  EXPECT_EQ(read_all(file), "two");
  EXPECT_EQ(fs::status(file).permissions() & fs::perms::all,
            fs::perms::owner_read | fs::perms::owner_write)
      << "a replaced file keeps its permissions";
  writer.write(real.string(), std::string("target"));
  fs::create_symlink(real, link);
  writer.write(link.string(), std::string("through the link"));
  EXPECT_TRUE(fs::is_symlink(link)) << "the link stays a link";
  EXPECT_EQ(read_all(real), "through the link");
  EXPECT_EQ(entries(dir), 3u) << "no temporary file left behind";
  EXPECT_THROW(writer.write((dir / "no" / "such.bin").string(), std::string("x")), WriteError);
  writer.write(file.string(), std::string("still usable"));
  EXPECT_EQ(read_all(file), "still usable");
  fs::remove_all(dir);
}

}  // namespace
}  // namespace skitter::core
