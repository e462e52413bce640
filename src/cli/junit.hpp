#pragma once
// JUnit XML, the report format CI systems read: one testsuite, one testcase per checked item.
#include <filesystem>
#include <string>
#include <vector>

namespace panelsim::cli {

struct JUnitCase {
  std::string name;
  std::string className;
  double seconds = 0.0;
  bool failed = false;
  std::string failureMessage;  // one line
  std::string failureText;     // details
};

void writeJUnit(const std::filesystem::path& file, const std::string& suite, const std::vector<JUnitCase>& cases);

}  // namespace panelsim::cli
