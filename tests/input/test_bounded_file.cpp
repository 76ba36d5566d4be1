// ReadRegularFile: only regular files, at once (a FIFO with no writer must not block), bounded.
#include <gtest/gtest.h>
#include <sys/stat.h>
#include <unistd.h>

#include <fstream>
#include <string>

#include "sim/input/bounded_file.hpp"

namespace bipednav::sim::input {
namespace {

std::string TempPath(const std::string& name) {
  return ::testing::TempDir() + "/bounded_file_" + std::to_string(getpid()) + "_" + name;
}

TEST(BoundedFile, ReadsARegularFileWhole) {
  const std::string path = TempPath("ok.txt");
  std::ofstream(path) << "name: x\n";
  auto text = ReadRegularFile(path, 100, "scenario file");
  ASSERT_TRUE(text.ok()) << text.error();
  EXPECT_EQ(*text, "name: x\n");
  auto exact = ReadRegularFile(path, 8, "scenario file");
  ASSERT_TRUE(exact.ok()) << exact.error();
  std::remove(path.c_str());
}

TEST(BoundedFile, RefusesAFileOverTheLimitNamingBoth) {
  const std::string path = TempPath("big.txt");
  std::ofstream(path) << std::string(2048, 'a');
  auto r = ReadRegularFile(path, 1024, "scenario file");
  ASSERT_FALSE(r.ok());
  EXPECT_EQ(r.error(), path + ": cannot read the scenario file: it has 2048 bytes (the limit is 1 KiB)");
  std::remove(path.c_str());
}

TEST(BoundedFile, RefusesAFifoAtOnceWithoutWaitingForAWriter) {
  const std::string path = TempPath("fifo");
  ASSERT_EQ(mkfifo(path.c_str(), 0600), 0);
  auto r = ReadRegularFile(path, 1024, "scenario file");  // blocked forever before the fix
  ASSERT_FALSE(r.ok());
  EXPECT_EQ(r.error(), path + ": cannot read the scenario file: it is a FIFO, not a regular file");
  std::remove(path.c_str());
}

TEST(BoundedFile, RefusesDevicesAndDirectories) {
  auto zero = ReadRegularFile("/dev/zero", 1024, "scenario file");  // endless before the fix
  ASSERT_FALSE(zero.ok());
  EXPECT_NE(zero.error().find("a character device, not a regular file"), std::string::npos) << zero.error();
  auto dir = ReadRegularFile(::testing::TempDir(), 1024, "scenario file");
  ASSERT_FALSE(dir.ok());
  EXPECT_NE(dir.error().find("a directory, not a regular file"), std::string::npos) << dir.error();
}

TEST(BoundedFile, MissingFileGivesTheSystemReason) {
  auto r = ReadRegularFile("/nonexistent/dir/x.yaml", 1024, "scenario file");
  ASSERT_FALSE(r.ok());
  EXPECT_EQ(r.error(), "/nonexistent/dir/x.yaml: cannot read the scenario file: No such file or directory");
}

TEST(BoundedFile, FormatsSizes) {
  EXPECT_EQ(FormatBytes(1u << 20), "1 MiB");
  EXPECT_EQ(FormatBytes(512u << 10), "512 KiB");
  EXPECT_EQ(FormatBytes(300), "300 bytes");
}

}  // namespace
}  // namespace bipednav::sim::input
