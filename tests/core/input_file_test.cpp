#include "core/input_file.hpp"

#include <gtest/gtest.h>

#include <filesystem>
#include <fstream>
#include <functional>

#include "core/error.hpp"

using namespace panelsim::core;

namespace {
std::string errorOf(const std::function<void()>& f) {
  try {
    f();
  } catch (const InputError& e) {
    return e.what();
  }
  return "";
}
}  // namespace

TEST(InputFile, ReadsAFileWithinTheLimit) {
  const auto file = std::filesystem::temp_directory_path() / "panelsim_input_file_test.txt";
  { std::ofstream(file) << "twelve bytes"; }
  EXPECT_EQ(readInputFile(file, 12, "a test file"), "twelve bytes");
  EXPECT_EQ(errorOf([&] { readInputFile(file, 11, "a test file"); }), file.string() + ": is 12 bytes, more than the 11 bytes a test file may have");
  std::filesystem::remove(file);
}

TEST(InputFile, MissingFoldersAndDevicesAreLocatedErrors) {
  EXPECT_EQ(errorOf([] { checkInputFile("/nonexistent/x.yaml", kMiB, "a YAML file"); }), "/nonexistent/x.yaml: no such file");
  const std::string tooLong = "/tmp/" + std::string(300, 'x') + ".yaml";
  EXPECT_EQ(errorOf([&] { checkInputFile(tooLong, kMiB, "a YAML file"); }), tooLong + ": cannot open: File name too long");
  const auto dir = std::filesystem::temp_directory_path();
  EXPECT_EQ(errorOf([&] { checkInputFile(dir, kMiB, "a YAML file"); }), dir.string() + ": is a folder, not a YAML file");
  EXPECT_EQ(errorOf([] { checkInputFile("/dev/zero", kMiB, "a mesh"); }), "/dev/zero: is not a regular file (a mesh must be one)");
}

TEST(InputFile, FormatsSizes) {
  EXPECT_EQ(formatBytes(512), "512 bytes");
  EXPECT_EQ(formatBytes(4 * kMiB), "4 MiB");
  EXPECT_EQ(formatBytes(2ull << 30), "2 GiB");
}
