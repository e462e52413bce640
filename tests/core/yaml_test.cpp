#include "core/yaml.hpp"

#include <gtest/gtest.h>

#include <filesystem>
#include <fstream>
#include <functional>

using namespace panelsim::core;

namespace {
YamlMap parse(const std::string& text) { return YamlMap(YAML::Load(text), "test.yaml", ""); }

std::string errorOf(const std::function<void()>& f) {
  try {
    f();
  } catch (const InputError& e) {
    return e.what();
  }
  return "";
}
}  // namespace

TEST(YamlMap, ReadsWhatIsThereAndKeepsDefaults) {
  YamlMap m = parse("a: 1.5\nb: [1, 2, 3]\nflag: true\n");
  double a = 0, missing = 7;
  Vec3 b = Vec3::Zero();
  bool flag = false;
  m.read("a", a);
  m.read("missing", missing);
  m.read("b", b);
  m.read("flag", flag);
  m.finish();
  EXPECT_EQ(a, 1.5);
  EXPECT_EQ(missing, 7);
  EXPECT_EQ(b, Vec3(1, 2, 3));
  EXPECT_TRUE(flag);
}

TEST(YamlMap, UnknownKeyIsLocatedWithAHint) {
  YamlMap m = parse("mass: 1\nfrictoin: 2\n");
  double mass = 0, friction = 0;
  m.read("mass", mass);
  m.read("friction", friction);
  EXPECT_EQ(errorOf([&] { m.finish(); }), "test.yaml:2: frictoin: unknown key (did you mean 'friction'?)");
}

TEST(YamlMap, BoundsAndNonFiniteNumbers) {
  YamlMap m = parse("x:\n  neg: -1\n  nan: .nan\n  inf: inf\n  word: abc\n");
  YamlMap x = m.map("x");
  double v = 0;
  EXPECT_EQ(errorOf([&] { x.read("neg", v, Bound::nonNegative()); }), "test.yaml:2: x.neg: must be >= 0, got -1");
  EXPECT_EQ(errorOf([&] { x.read("nan", v); }), "test.yaml:3: x.nan: must be a finite number, got nan");
  EXPECT_EQ(errorOf([&] { x.read("inf", v); }), "test.yaml:4: x.inf: must be a finite number, got inf");
  EXPECT_EQ(errorOf([&] { x.read("word", v); }), "test.yaml:5: x.word: expected a number, got 'abc'");
}

TEST(YamlMap, AFileNameTheSystemRefusesIsTheKeysError) {
  // A quoted scalar left open runs on over the next lines into one name longer than NAME_MAX (in
  // a folder that exists, else the missing folder is what the system says).
  YamlMap m = parse("world: '/tmp/tank.yaml\ntasks: valve\n" + std::string(300, 'v') + ": 1\n");
  std::filesystem::path world;
  const std::string error = errorOf([&] { m.readPath("world", world); });
  EXPECT_EQ(error.rfind("test.yaml:1: world: cannot look for '", 0), 0u) << error;
  EXPECT_NE(error.find("': File name too long"), std::string::npos) << error;
  YamlMap missing = parse("world: nowhere.yaml\n");
  EXPECT_EQ(errorOf([&] { missing.readPath("world", world); }), "test.yaml:1: world: no such file: nowhere.yaml");
}

TEST(YamlMap, DegreesSuffix) {
  YamlMap m = parse("a: 90deg\n");
  double a = 0;
  m.read("a", a);
  EXPECT_NEAR(a, M_PI / 2, 1e-15);
}

TEST(YamlMap, PoseAndLists) {
  YamlMap m = parse("p: {xyz: [1, 2, 3], rpy: [0, 0, 1.5707963267948966]}\nl: [1, x]\n");
  Pose p = Pose::Identity();
  m.read("p", p);
  EXPECT_LT((p.translation() - Vec3(1, 2, 3)).norm(), 1e-12);
  std::vector<double> l;
  EXPECT_EQ(errorOf([&] { m.read("l", l); }), "test.yaml:2: l[1]: expected a number, got 'x'");
}

TEST(YamlMap, SetByPathCreatesMapsAndIndexesLists) {
  YAML::Node root = YAML::Load("a: {b: 1}\nlist: [1, 2]\n");
  setByPath(root, "a.c.d", YAML::Node(5));
  setByPath(root, "list.1", YAML::Node(9));
  EXPECT_EQ(root["a"]["c"]["d"].as<int>(), 5);
  EXPECT_EQ(root["list"][1].as<int>(), 9);
  EXPECT_FALSE(errorOf([&] { setByPath(root, "list.7", YAML::Node(1)); }).empty());
}

TEST(YamlMap, AMappingOfIndicesChangesElementsOfTheDefault) {
  YamlMap m = parse("offset: {1: 0.5}\nbad: {7: 1}\n");
  std::vector<double> offset{0, 0, 0, 0}, bad{0, 0};
  m.read("offset", offset);
  EXPECT_EQ(offset, (std::vector<double>{0, 0.5, 0, 0}));
  EXPECT_EQ(errorOf([&] { m.read("bad", bad); }), "test.yaml:2: bad[7]: not an index of this list of 2");
}

TEST(YamlDocument, DuplicateKeysNameBothLinesAtEveryLevel) {
  EXPECT_EQ(errorOf([] { YamlMap::parse("name: a\nseed: 1\nname: b\n", "w.yaml"); }), "w.yaml:3: name: duplicate key (first at line 1)");
  EXPECT_EQ(errorOf([] { YamlMap::parse("panel:\n  valve:\n    mass: 1\n    mass: 2\n", "w.yaml"); }),
            "w.yaml:4: panel.valve.mass: duplicate key (first at line 3)");
  // Inside a list of mappings, and in flow style.
  EXPECT_EQ(errorOf([] { YamlMap::parse("panel:\n  obstacles:\n    - {name: bar, mesh: a.obj}\n    - name: x\n      name: y\n", "w.yaml"); }),
            "w.yaml:5: panel.obstacles.1.name: duplicate key (first at line 4)");
  EXPECT_EQ(errorOf([] { YamlMap::parse("f: {a: 1, b: 2, a: 3}\n", "w.yaml"); }), "w.yaml:1: f.a: duplicate key (first at line 1)");
  // The same key in two different mappings is no duplicate.
  EXPECT_EQ(errorOf([] { YamlMap::parse("a: {x: 1}\nb: {x: 1}\nl: [{x: 1}, {x: 2}]\n", "w.yaml"); }), "");
}

TEST(YamlDocument, AKeyMustBeASingleWord) {
  EXPECT_EQ(errorOf([] { YamlMap::parse("a:\n  ? [1, 2]\n  : 3\n", "w.yaml"); }), "w.yaml:2: a: a key must be a single word, got a list");
}

TEST(YamlDocument, AnAliasBombIsRefusedWithinTheNodeLimit) {
  // Each level doubles: 2^30 values from 32 lines. The walk stops at kMaxYamlNodes.
  std::string text = "l0: &l0 [x, x]\n";
  for (int i = 1; i <= 30; ++i) {
    text += "l" + std::to_string(i) + ": &l" + std::to_string(i) + " [*l" + std::to_string(i - 1) + ", *l" + std::to_string(i - 1) + "]\n";
  }
  const std::string e = errorOf([&] { YamlMap::parse(text, "bomb.yaml"); });
  EXPECT_NE(e.find("bomb.yaml:"), std::string::npos) << e;
  EXPECT_NE(e.find("more than 1000000 values, counting each use of an alias"), std::string::npos) << e;
  // A few aliases are fine.
  EXPECT_EQ(errorOf([] { YamlMap::parse("a: &p [1, 2]\nb: *p\n", "w.yaml"); }), "");
}

TEST(YamlDocument, BrokenAndTooDeepYamlAreLocated) {
  EXPECT_EQ(errorOf([] { YamlMap::parse("a: [1, 2\n", "w.yaml"); }).rfind("w.yaml:", 0), 0u);
  const std::string deep = "a: " + std::string(5000, '[') + std::string(5000, ']') + "\n";
  EXPECT_EQ(errorOf([&] { YamlMap::parse(deep, "w.yaml"); }).rfind("w.yaml:1: broken YAML", 0), 0u);
}

TEST(YamlDocument, LoadFileChecksTheSizeFirst) {
  const auto file = std::filesystem::temp_directory_path() / "panelsim_yaml_test_huge.yaml";
  { std::ofstream(file) << "a: 1\n"; }
  std::filesystem::resize_file(file, 2ull << 30);  // 2 GiB, sparse: nothing is written or read
  EXPECT_EQ(errorOf([&] { YamlMap::loadFile(file); }), file.string() + ": is 2 GiB, more than the 4 MiB a YAML file may have");
  std::filesystem::remove(file);
}

TEST(YamlMap, AMappingOfIndicesChangesOneComponentOfAVectorOrAPose) {
  // How a study factor such as "panel.pose.rpy.2" reaches a pose the file does not write out.
  YamlMap m = parse("v: {2: 5}\np: {rpy: {2: 0.5}, xyz: {0: -1}}\nbad: {3: 1}\n");
  Vec3 v(1, 2, 3);
  m.read("v", v);
  EXPECT_EQ(v, Vec3(1, 2, 5));
  Pose p = makePose({1, 2, 3}, {0.1, 0.2, 0.3});
  m.read("p", p);
  EXPECT_LT((p.translation() - Vec3(-1, 2, 3)).norm(), 1e-12);
  EXPECT_LT((rpyFromRotation(p.linear()) - Vec3(0.1, 0.2, 0.5)).norm(), 1e-12);
  Vec3 bad = Vec3::Zero();
  EXPECT_EQ(errorOf([&] { m.read("bad", bad); }), "test.yaml:3: bad[3]: not an index of this list of 3");
}
