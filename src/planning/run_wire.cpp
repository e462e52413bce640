#include "planning/run_wire.hpp"

#include <cctype>

namespace panelsim::planning {
namespace {

using Map = std::map<std::string, std::string>;

void put(std::string& out, const std::string& text) { out += std::to_string(text.size()) + ":" + text; }

void putMap(std::string& out, const Map& map) {
  put(out, std::to_string(map.size()));
  for (const auto& [key, value] : map) {
    put(out, key);
    put(out, value);
  }
}

// Reads the fields of one message body in order.
class Reader {
 public:
  explicit Reader(const std::string& body) : body_(body) {}

  std::string text() {
    const std::size_t colon = body_.find(':', at_);
    if (colon == std::string::npos || colon == at_) throw std::runtime_error("benchmark message: a field without its length");
    const std::size_t length = count(body_.substr(at_, colon - at_));
    if (colon + 1 + length > body_.size()) throw std::runtime_error("benchmark message: a field longer than its message");
    at_ = colon + 1 + length;
    return body_.substr(colon + 1, length);
  }
  std::size_t number() { return count(text()); }
  Map map() {
    Map out;
    for (std::size_t n = number(); n > 0; --n) {
      std::string key = text();
      out[key] = text();
    }
    return out;
  }
  bool done() const { return at_ == body_.size(); }

  static std::size_t count(const std::string& digits) {
    if (digits.empty() || digits.size() > 18) throw std::runtime_error("benchmark message: a bad count '" + digits + "'");
    for (const char c : digits)
      if (!std::isdigit(static_cast<unsigned char>(c))) throw std::runtime_error("benchmark message: a bad count '" + digits + "'");
    return std::stoull(digits);
  }

 private:
  const std::string& body_;
  std::size_t at_ = 0;
};

}  // namespace

std::string encodeRun(int run, const PlannerRun& record) {
  std::string body;
  put(body, std::to_string(run));
  put(body, record.crash);
  putMap(body, record.properties);
  put(body, std::to_string(record.progress.size()));
  for (const Map& sample : record.progress) putMap(body, sample);
  return std::to_string(body.size()) + "\n" + body;
}

std::vector<std::pair<int, PlannerRun>> takeRuns(std::string& buffer) {
  std::vector<std::pair<int, PlannerRun>> out;
  std::size_t at = 0;
  while (true) {
    const std::size_t newline = buffer.find('\n', at);
    if (newline == std::string::npos) break;
    const std::size_t length = Reader::count(buffer.substr(at, newline - at));
    if (buffer.size() - (newline + 1) < length) break;
    const std::string body = buffer.substr(newline + 1, length);
    Reader reader(body);
    const auto run = static_cast<int>(reader.number());
    PlannerRun record;
    record.crash = reader.text();
    record.properties = reader.map();
    for (std::size_t n = reader.number(); n > 0; --n) record.progress.push_back(reader.map());
    if (!reader.done()) throw std::runtime_error("benchmark message: bytes after the last field");
    out.emplace_back(run, std::move(record));
    at = newline + 1 + length;
  }
  buffer.erase(0, at);
  return out;
}

}  // namespace panelsim::planning
