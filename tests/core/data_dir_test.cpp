#include "core/data_dir.hpp"

#include <gtest/gtest.h>

#include <cstdlib>
#include <filesystem>
#include <fstream>

using namespace panelsim::core;

namespace {
// A fake install prefix: P/lib/libpanelsim.so, P/bin/panelsim and, when asked, P/share/panelsim/worlds.
std::filesystem::path fakePrefix(bool withData) {
  const auto p = std::filesystem::temp_directory_path() / (withData ? "panelsim_prefix_data" : "panelsim_prefix_empty");
  std::filesystem::remove_all(p);
  std::filesystem::create_directories(p / "lib");
  std::filesystem::create_directories(p / "bin");
  if (withData) std::filesystem::create_directories(p / "share" / "panelsim" / "worlds");
  return p;
}
}  // namespace

TEST(DataDir, FindsTheInstalledDataRelativeToTheBinary) {
  const auto p = fakePrefix(true);
  EXPECT_EQ(installedDataDir(p / "lib" / "libpanelsim.so", "../share/panelsim"), p / "share" / "panelsim");
  EXPECT_EQ(installedDataDir(p / "bin" / "panelsim", "../share/panelsim"), p / "share" / "panelsim");
  std::filesystem::remove_all(p);
}

TEST(DataDir, APrefixWithoutDataIsNotTaken) {
  const auto p = fakePrefix(false);
  EXPECT_FALSE(installedDataDir(p / "lib" / "libpanelsim.so", "../share/panelsim"));
  std::filesystem::remove_all(p);
}

TEST(DataDir, TheEnvironmentWinsElseTheSourceTreeOfABuildNeverInstalled) {
  ::unsetenv("PANELSIM_DATA_DIR");
  // This test binary lives in the build tree, where nothing is installed beside it.
  EXPECT_EQ(dataDir(), std::filesystem::path(PANELSIM_SOURCE_DIR));
  EXPECT_TRUE(std::filesystem::exists(dataDir() / "worlds" / "tank.yaml"));
  ::setenv("PANELSIM_DATA_DIR", "/somewhere/else", 1);
  EXPECT_EQ(dataDir(), std::filesystem::path("/somewhere/else"));
  ::unsetenv("PANELSIM_DATA_DIR");
}
