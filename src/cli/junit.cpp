#include "cli/junit.hpp"

#include <fstream>

#include "core/error.hpp"

namespace panelsim::cli {
namespace {

std::string escaped(const std::string& text) {
  std::string out;
  for (const char c : text) {
    switch (c) {
      case '&': out += "&amp;"; break;
      case '<': out += "&lt;"; break;
      case '>': out += "&gt;"; break;
      case '"': out += "&quot;"; break;
      case '\'': out += "&apos;"; break;
      default: out += c;
    }
  }
  return out;
}

}  // namespace

void writeJUnit(const std::filesystem::path& file, const std::string& suite, const std::vector<JUnitCase>& cases) {
  std::ofstream out(file);
  if (!out) throw core::InputError({file.string(), 0}, "--junit", "cannot write the report");
  int failures = 0;
  double seconds = 0.0;
  for (const auto& c : cases) {
    failures += c.failed ? 1 : 0;
    seconds += c.seconds;
  }
  out << "<?xml version=\"1.0\" encoding=\"UTF-8\"?>\n";
  out << "<testsuites name=\"panelsim check\" tests=\"" << cases.size() << "\" failures=\"" << failures << "\" errors=\"0\" time=\"" << seconds
      << "\">\n";
  out << "  <testsuite name=\"" << escaped(suite) << "\" tests=\"" << cases.size() << "\" failures=\"" << failures
      << "\" errors=\"0\" skipped=\"0\" time=\"" << seconds << "\">\n";
  for (const auto& c : cases) {
    out << "    <testcase name=\"" << escaped(c.name) << "\" classname=\"" << escaped(c.className) << "\" time=\"" << c.seconds << "\"";
    if (!c.failed) {
      out << "/>\n";
      continue;
    }
    out << ">\n      <failure message=\"" << escaped(c.failureMessage) << "\" type=\"collision\">" << escaped(c.failureText)
        << "</failure>\n    </testcase>\n";
  }
  out << "  </testsuite>\n</testsuites>\n";
}

}  // namespace panelsim::cli
