#include "core/yaml.hpp"

#include <algorithm>
#include <cmath>
#include <cstdlib>
#include <map>
#include <sstream>

#include "core/input_file.hpp"

namespace panelsim::core {

namespace {
const char* kindName(const YAML::Node& n) {
  switch (n.Type()) {
    case YAML::NodeType::Map: return "a mapping";
    case YAML::NodeType::Sequence: return "a list";
    case YAML::NodeType::Null: return "nothing";
    default: return "a single value";
  }
}
}  // namespace

std::string Bound::violation(double value) const {
  if (!std::isfinite(value)) return "must be a finite number, got " + formatNumber(value);
  const bool belowMin = minExclusive ? value <= min : value < min;
  if (belowMin || value > max) {
    std::string want;
    if (std::isfinite(min) && std::isfinite(max)) {
      want = "must be in [" + formatNumber(min) + ", " + formatNumber(max) + "]";
    } else if (std::isfinite(min)) {
      want = std::string("must be ") + (minExclusive ? "> " : ">= ") + formatNumber(min);
    } else {
      want = "must be <= " + formatNumber(max);
    }
    return want + ", got " + formatNumber(value);
  }
  return "";
}

namespace {
// yaml-cpp keeps every pair of a mapping, so a key written twice would silently read as its
// first value; an alias shares the node it names, so a few lines can stand for 2^30 values
// (a "billion laughs"). One walk over the document rejects both, before any reader sees it.
struct DocumentWalk {
  const std::string& file;
  std::vector<std::string> path;  // the key path of the node being checked, built only for errors
  std::size_t count = 0;

  std::string keyPath() const {
    std::string out;
    for (const auto& part : path) out += (out.empty() ? "" : ".") + part;
    return out;
  }
  void check(const YAML::Node& node) {
    if (++count > kMaxYamlNodes) {
      throw InputError({file, node.Mark().line + 1}, keyPath(),
                       "more than " + std::to_string(kMaxYamlNodes) + " values, counting each use of an alias (*name) as a copy");
    }
    if (node.IsSequence()) {
      std::size_t i = 0;
      for (const auto& item : node) {
        path.push_back(std::to_string(i++));
        check(item);
        path.pop_back();
      }
    } else if (node.IsMap()) {
      std::map<std::string, int> firstLine;
      for (const auto& kv : node) {
        const int line = kv.first.Mark().line + 1;
        if (!kv.first.IsScalar()) throw InputError({file, line}, keyPath(), std::string("a key must be a single word, got ") + kindName(kv.first));
        path.push_back(kv.first.Scalar());
        if (const auto [it, fresh] = firstLine.emplace(path.back(), line); !fresh) {
          throw InputError({file, line}, keyPath(), "duplicate key (first at line " + std::to_string(it->second) + ")");
        }
        check(kv.second);
        path.pop_back();
      }
    }
  }
};
}  // namespace

YamlMap YamlMap::parse(const std::string& text, const std::string& file) {
  YAML::Node root;
  try {
    root = YAML::Load(text);
  } catch (const YAML::ParserException& e) {
    throw InputError({file, e.mark.line + 1}, "", "broken YAML: " + e.msg);
  } catch (const YAML::Exception& e) {
    throw InputError({file, 0}, "", std::string("cannot read: ") + e.what());
  }
  if (!root.IsMap()) {
    throw InputError({file, root.Mark().line + 1}, "", "the top level must be a mapping of keys to values");
  }
  DocumentWalk{file, {}, 0}.check(root);
  return YamlMap(root, file, "");
}

YamlMap YamlMap::loadFile(const std::filesystem::path& file) { return parse(readInputFile(file, kMaxYamlBytes, "a YAML file"), file.string()); }

YamlMap::YamlMap(YAML::Node node, std::string file, std::string keyPath)
    : node_(std::move(node)), file_(std::make_shared<const std::string>(std::move(file))), path_(std::move(keyPath)) {
  line_ = node_.Mark().line >= 0 ? node_.Mark().line + 1 : 0;
}

// Lookups go through a const node: yaml-cpp's non-const operator[] would insert the key.
bool YamlMap::has(const std::string& key) const {
  const YAML::Node& n = node_;
  return n.IsMap() && n[key].IsDefined();
}

std::string YamlMap::keyPath(const std::string& key) const { return path_.empty() ? key : path_ + "." + key; }

SourceLocation YamlMap::location(const std::string& key) const {
  // The line of the key itself (a block value starts on the line after it).
  if (has(key)) {
    for (const auto& kv : node_) {
      if (kv.first.Scalar() == key && kv.first.Mark().line >= 0) return {*file_, kv.first.Mark().line + 1};
    }
  }
  return {*file_, line_};
}

InputError YamlMap::error(const std::string& key, const std::string& message) const {
  return InputError(location(key), keyPath(key), message);
}

YAML::Node YamlMap::value(const std::string& key) {
  known_.insert(key);
  const YAML::Node& n = node_;
  return has(key) ? n[key] : YAML::Node(YAML::NodeType::Undefined);
}

double YamlMap::number(const std::string& key, const YAML::Node& n, Bound bound) const {
  if (!n.IsScalar()) throw error(key, std::string("expected a number, got ") + kindName(n));
  double v = 0.0;
  const std::string text = n.Scalar();
  // yaml-cpp reads ".nan"/".inf"; also catch plain "nan"/"inf", which users do write.
  std::string lower = text;
  std::transform(lower.begin(), lower.end(), lower.begin(), [](unsigned char c) { return std::tolower(c); });
  if (lower == "nan" || lower == ".nan") {
    v = std::nan("");
  } else if (lower == "inf" || lower == ".inf" || lower == "+inf" || lower == "+.inf") {
    v = INFINITY;
  } else if (lower == "-inf" || lower == "-.inf") {
    v = -INFINITY;
  } else if (lower.size() > 3 && lower.compare(lower.size() - 3, 3, "deg") == 0) {
    // Angles may be written in degrees with a suffix ("5deg"); panelsim works in radians.
    YAML::Node prefix(text.substr(0, text.size() - 3));
    if (!YAML::convert<double>::decode(prefix, v)) throw error(key, "expected a number, got '" + text + "'");
    v *= M_PI / 180.0;
  } else if (!YAML::convert<double>::decode(n, v)) {
    throw error(key, "expected a number, got '" + text + "'");
  }
  if (const std::string bad = bound.violation(v); !bad.empty()) throw error(key, bad);
  return v;
}

void YamlMap::read(const std::string& key, double& out, Bound bound) {
  const YAML::Node n = value(key);
  if (n) out = number(key, n, bound);
}

void YamlMap::read(const std::string& key, int& out, Bound bound) {
  const YAML::Node n = value(key);
  if (!n) return;
  const double v = number(key, n, bound);
  if (v != std::floor(v) || std::abs(v) > 2e9) throw error(key, "expected a whole number, got " + n.Scalar());
  out = static_cast<int>(v);
}

void YamlMap::read(const std::string& key, bool& out) {
  const YAML::Node n = value(key);
  if (!n) return;
  if (!n.IsScalar() || !YAML::convert<bool>::decode(n, out)) {
    throw error(key, "expected true or false, got " + (n.IsScalar() ? "'" + n.Scalar() + "'" : std::string(kindName(n))));
  }
}

void YamlMap::read(const std::string& key, std::string& out) {
  const YAML::Node n = value(key);
  if (!n) return;
  if (!n.IsScalar()) throw error(key, std::string("expected a word, got ") + kindName(n));
  out = n.Scalar();
}

void YamlMap::read(const std::string& key, std::vector<double>& out, Bound bound) {
  const YAML::Node n = value(key);
  if (!n) return;
  if (n.IsMap()) {
    // {index: value, ...} changes single elements of the default list: how a study factor such
    // as "arm.encoders.offset.1" reaches a list the world file does not write out.
    for (const auto& kv : n) {
      const std::string index = kv.first.Scalar();
      char* end = nullptr;
      const long i = std::strtol(index.c_str(), &end, 10);
      const std::string element = key + "[" + index + "]";
      if (index.empty() || *end != '\0' || i < 0 || static_cast<std::size_t>(i) >= out.size()) {
        throw InputError(location(key), keyPath(element), "not an index of this list of " + std::to_string(out.size()));
      }
      out[static_cast<std::size_t>(i)] = number(key, kv.second, bound);
    }
    return;
  }
  if (!n.IsSequence()) throw error(key, std::string("expected a list of numbers, got ") + kindName(n));
  std::vector<double> values;
  for (std::size_t i = 0; i < n.size(); ++i) {
    const std::string element = key + "[" + std::to_string(i) + "]";
    if (!n[i].IsScalar()) throw InputError(location(key), keyPath(element), std::string("expected a number, got ") + kindName(n[i]));
    double v = 0.0;
    try {
      v = number(key, n[i], bound);
    } catch (const InputError& e) {
      // Re-locate the message at the element.
      const std::string what = e.what();
      const auto at = what.find(keyPath(key) + ": ");
      throw InputError(location(key), keyPath(element), at == std::string::npos ? what : what.substr(at + keyPath(key).size() + 2));
    }
    values.push_back(v);
  }
  out = std::move(values);
}

void YamlMap::read(const std::string& key, Vec3& out, Bound bound) {
  // Starts from the current value, so that {index: number} edits one component of a vector the
  // file does not write out ("panel.pose.rpy.2" as a study factor).
  std::vector<double> v{out.x(), out.y(), out.z()};
  read(key, v, bound);
  if (!has(key)) return;
  if (v.size() != 3) throw error(key, "expected a list of 3 numbers, got " + std::to_string(v.size()));
  out = Vec3(v[0], v[1], v[2]);
}

void YamlMap::readUniform(const std::string& key, std::vector<double>& out, std::size_t n, Bound bound, const std::string& counted) {
  const YAML::Node& self = node_;
  const YAML::Node node = has(key) ? self[key] : YAML::Node(YAML::NodeType::Undefined);
  if (node && node.IsScalar()) {
    double v = 0.0;
    read(key, v, bound);
    out.assign(n, v);
    return;
  }
  if (node && node.IsMap()) {
    out.resize(n);
    read(key, out, bound);
    return;
  }
  std::vector<double> v;
  read(key, v, bound);
  if (!has(key)) return;
  if (v.size() != n) {
    throw error(key, "expected " + std::to_string(n) + " numbers" + (counted.empty() ? "" : " (" + counted + ")") + " or one number for all, got " +
                         std::to_string(v.size()));
  }
  out = std::move(v);
}

void YamlMap::read(const std::string& key, Pose& out) {
  if (!has(key)) {
    known_.insert(key);
    return;
  }
  YamlMap m = map(key);
  Vec3 xyz = out.translation();
  Vec3 rpy = rpyFromRotation(out.linear());
  m.read("xyz", xyz);
  m.read("rpy", rpy);
  m.finish();
  out = makePose(xyz, rpy);
}

void YamlMap::readPath(const std::string& key, std::filesystem::path& out) {
  std::string text;
  read(key, text);
  if (!has(key)) return;
  if (text.empty()) throw error(key, "expected a file name, got an empty string");
  std::filesystem::path p(text);
  if (p.is_relative()) p = std::filesystem::path(*file_).parent_path() / p;
  // Not the throwing exists(): a name the system refuses (longer than NAME_MAX, as a quoted
  // scalar that runs on over the following lines gives; found by fuzz_study) is the key's error.
  std::error_code ec;
  const bool found = std::filesystem::exists(p, ec);
  if (ec) throw error(key, "cannot look for '" + p.string() + "': " + ec.message());
  if (!found) throw error(key, "no such file: " + p.string());
  out = p.lexically_normal();
}

void YamlMap::require(const std::string& key) const {
  if (!has(key)) throw InputError(location(key), keyPath(key), "missing (this key is required)");
}

YamlMap YamlMap::map(const std::string& key) {
  const YAML::Node n = value(key);
  if (n && !n.IsMap() && !n.IsNull()) throw error(key, std::string("expected a mapping of keys to values, got ") + kindName(n));
  YamlMap sub(n && n.IsMap() ? n : YAML::Node(YAML::NodeType::Map), "", keyPath(key));
  sub.file_ = file_;
  // An absent or empty map has no position of its own: its errors point at its parent.
  sub.line_ = n && n.Mark().line >= 0 ? n.Mark().line + 1 : location(key).line;
  return sub;
}

std::vector<std::string> YamlMap::keys() const {
  std::vector<std::string> out;
  if (!node_.IsMap()) return out;
  for (const auto& kv : node_) out.push_back(kv.first.Scalar());
  return out;
}

namespace {
std::size_t editDistance(const std::string& a, const std::string& b) {
  std::vector<std::size_t> row(b.size() + 1);
  for (std::size_t j = 0; j <= b.size(); ++j) row[j] = j;
  for (std::size_t i = 1; i <= a.size(); ++i) {
    std::size_t diag = row[0];
    row[0] = i;
    for (std::size_t j = 1; j <= b.size(); ++j) {
      const std::size_t up = row[j];
      row[j] = std::min({row[j] + 1, row[j - 1] + 1, diag + (a[i - 1] == b[j - 1] ? 0 : 1)});
      diag = up;
    }
  }
  return row[b.size()];
}
}  // namespace

void YamlMap::finish() const {
  if (!node_.IsMap()) return;
  for (const auto& kv : node_) {
    const std::string& key = kv.first.Scalar();
    if (known_.count(key)) continue;
    std::string hint;
    std::size_t best = 3;
    for (const auto& k : known_) {
      if (const std::size_t d = editDistance(key, k); d < best) {
        best = d;
        hint = k;
      }
    }
    std::string message = "unknown key";
    if (!hint.empty()) {
      message += " (did you mean '" + hint + "'?)";
    } else if (!known_.empty()) {
      std::string all;
      for (const auto& k : known_) all += (all.empty() ? "" : ", ") + k;
      message += " (known here: " + all + ")";
    }
    throw InputError({*file_, kv.first.Mark().line + 1}, keyPath(key), message);
  }
}

void setByPath(YAML::Node root, const std::string& keyPath, const YAML::Node& value) {
  std::stringstream parts(keyPath);
  std::string part;
  std::vector<std::string> keys;
  while (std::getline(parts, part, '.')) keys.push_back(part);
  if (keys.empty() || keyPath.empty()) throw InputError("empty key path");
  // Walk maps by key and lists by index ("arm.encoders.offset.1"), creating maps on the way.
  YAML::Node node = root;
  for (std::size_t i = 0; i < keys.size(); ++i) {
    const std::string& key = keys[i];
    const bool last = i + 1 == keys.size();
    if (node.IsSequence()) {
      char* end = nullptr;
      const long index = std::strtol(key.c_str(), &end, 10);
      if (*end != '\0' || index < 0 || static_cast<std::size_t>(index) >= node.size()) {
        throw InputError({}, keyPath, "'" + key + "' is not an index of a list of " + std::to_string(node.size()));
      }
      if (last) {
        node[static_cast<std::size_t>(index)] = value;
        return;
      }
      node.reset(node[static_cast<std::size_t>(index)]);
      continue;
    }
    if (node.IsScalar()) throw InputError({}, keyPath, "'" + keys[i - 1] + "' holds a value, not a mapping");
    if (last) {
      node[key] = value;
      return;
    }
    if (!node[key]) node[key] = YAML::Node(YAML::NodeType::Map);
    node.reset(node[key]);
  }
}

}  // namespace panelsim::core
