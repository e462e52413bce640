#include "model/mesh.hpp"

#include <gtest/gtest.h>

#include <cmath>
#include <fstream>
#include <utility>
#include <vector>

#include "core/error.hpp"
#include "model/test_support.hpp"

using namespace panelsim;

TEST(Mesh, TheProjectMeshesAreClosedAndAtRealSize) {
  const auto dir = test::sourceDir() / "meshes";
  const model::TriangleMesh panel = model::loadMesh({dir / "panel.obj"});
  const auto box = panel.bounds();
  EXPECT_NEAR(box.max().x() - box.min().x(), 1.0, 1e-6);  // 1 × 0.8 m board
  EXPECT_NEAR(box.max().y() - box.min().y(), 0.8, 1e-6);
  const model::TriangleMesh valve = model::loadMesh({dir / "valve_handle.obj"});
  EXPECT_NEAR(valve.bounds().max().y() - valve.bounds().min().y(), 0.08, 1e-6);  // the T-bar is 8 cm
  EXPECT_NEAR(valve.bounds().max().z(), 0.097, 1e-6);                               // on a 9 cm stem
  for (const auto& entry : std::filesystem::directory_iterator(dir)) {
    const model::TriangleMesh m = model::loadMesh({entry.path()});
    EXPECT_GT(m.volume(), 0.0) << entry.path() << ": closed and facing outward";
  }
}

TEST(Mesh, ScaleAndOriginApply) {
  model::MeshRef ref{test::sourceDir() / "meshes" / "valve_handle.obj", 1000.0, core::makePose({0, 1, 0}, {0, 0, 0})};
  const model::TriangleMesh m = model::loadMesh(ref);
  EXPECT_NEAR(m.bounds().min().y(), 1.0 - 40.0, 1e-6);  // the 8 cm T-bar along y, in mm, moved 1 m
}

namespace {
std::string message(const std::filesystem::path& p) {
  try {
    model::loadMesh({p});
  } catch (const core::InputError& e) {
    return std::string(e.what());
  }
  return std::string();
}
}  // namespace

TEST(Mesh, LoadErrorsNameTheFileAndTheReason) {
  const auto dir = std::filesystem::temp_directory_path();
  std::ofstream(dir / "panelsim_bad.obj") << "this is not an obj file\nv 1 2\nf 1 2 3\n";
  std::ofstream(dir / "panelsim_mesh.osg") << "osg";
  std::ofstream(dir / "panelsim_mesh.ply") << "ply\nformat ascii 1.0\nelement vertex 0\nend_header\n";
  std::ofstream(dir / "panelsim_nan.obj") << "v 0 0 0\nv 1 0 0\nv 0 nan 0\nf 1 2 3\n";
  EXPECT_EQ(message(dir / "absent.obj"), (dir / "absent.obj").string() + ": no such file");
  EXPECT_NE(message(dir / "panelsim_mesh.osg").find("unsupported mesh format '.osg' (panelsim reads OBJ and STL)"), std::string::npos);
  // assimp reads PLY, but the project documents OBJ and STL only.
  EXPECT_NE(message(dir / "panelsim_mesh.ply").find("unsupported mesh format '.ply'"), std::string::npos);
  EXPECT_EQ(message(dir / "panelsim_nan.obj"), (dir / "panelsim_nan.obj").string() + ": vertex 3 is not a finite point");
  const std::string bad = message(dir / "panelsim_bad.obj");
  EXPECT_NE(bad.find("panelsim_bad.obj"), std::string::npos) << bad;
}

TEST(Mesh, FilesPastTheLimitsAreRefusedBeforeTheyAreRead) {
  const auto dir = std::filesystem::temp_directory_path() / "panelsim_mesh_limits";
  std::filesystem::create_directories(dir);
  // 2 GiB, sparse: nothing is written, and nothing may be read.
  const auto huge = dir / "huge.stl";
  std::ofstream(huge) << "solid huge\n";
  std::filesystem::resize_file(huge, 2ull << 30);
  EXPECT_EQ(message(huge), huge.string() + ": is 2 GiB, more than the 64 MiB a mesh file may have");
  // A material library an OBJ names is not read at all (withoutMaterialLibraries).
  std::ofstream(dir / "huge.mtl") << "newmtl a\n";
  std::filesystem::resize_file(dir / "huge.mtl", 2ull << 30);
  std::ofstream(dir / "with_mtl.obj") << "mtllib huge.mtl\nv 0 0 0\nv 1 0 0\nv 0 1 0\nf 1 2 3\n";
  EXPECT_EQ(model::loadMesh({dir / "with_mtl.obj"}).triangles.size(), 1u);
  std::filesystem::remove_all(dir);
}

TEST(Mesh, AFileWithAByteOrderMarkIsRefusedBeforeAssimpConvertsIt) {
  // assimp 5.2 converts these in place and overruns its buffer (mesh.cpp says where).
  const auto dir = std::filesystem::temp_directory_path() / "panelsim_mesh_bom";
  std::filesystem::create_directories(dir);
  const std::string tail = "solid a\nfacet normal 0 0 1\n outer loop\n  vertex 0 0 0\n  vertex 1 0 0\n  vertex 0 1 0\n endloop\nendfacet\nendsolid a\n";
  const std::vector<std::pair<std::string, std::string>> marks = {
      {"utf8", "\xEF\xBB\xBF"}, {"utf16le", "\xFF\xFE"}, {"utf16be", "\xFE\xFF"},
      {"utf32le", std::string("\xFF\xFE\x00\x00", 4)}, {"utf32be", std::string("\x00\x00\xFE\xFF", 4)}};
  const std::string why = ": starts with a Unicode byte-order mark, which assimp 5.2 mishandles (save it as plain ASCII or binary)";
  for (const auto& [name, mark] : marks) {
    const auto stl = dir / (name + ".stl");
    std::ofstream(stl, std::ios::binary) << mark << tail;
    EXPECT_EQ(message(stl), stl.string() + why) << name;
    const auto obj = dir / (name + ".obj");
    std::ofstream(obj, std::ios::binary) << mark << "v 0 0 0\nv 1 0 0\nv 0 1 0\nf 1 2 3\n";
    EXPECT_EQ(message(obj), obj.string() + why) << name;
  }
  // The same STL without a mark loads.
  std::ofstream(dir / "plain.stl") << tail;
  EXPECT_EQ(model::loadMesh({dir / "plain.stl"}).triangles.size(), 1u);
  std::filesystem::remove_all(dir);
}

TEST(Mesh, AnObjsMaterialLibrariesAreNeverGivenToAssimp) {
  // assimp 5.2 crashes on these two (fuzz_mesh): from the keyword on the line is a comment for it
  // now, and so are the lines a backslash joins to a material library's (not a face to build).
  const auto dir = std::filesystem::temp_directory_path() / "panelsim_mesh_mtllib";
  std::filesystem::create_directories(dir);
  std::ofstream(dir / "crash.obj") << "mtllib a /abcde://";
  EXPECT_NE(message(dir / "crash.obj").find("assimp cannot load it"), std::string::npos) << message(dir / "crash.obj");
  std::ofstream(dir / "nul.obj", std::ios::binary) << "map_Psb st24-ve/\n" << std::string("q\0\0\0mtllib stev", 15);
  EXPECT_NE(message(dir / "nul.obj").find("assimp cannot load it"), std::string::npos) << message(dir / "nul.obj");
  std::ofstream(dir / "split.obj", std::ios::binary) << "mtlli\\\n" << std::string("b iJ\0norm\0\0liitlf", 18);
  EXPECT_NE(message(dir / "split.obj").find("assimp cannot load it"), std::string::npos) << message(dir / "split.obj");
  std::ofstream(dir / "joined.obj") << "v 0 0 0\nv 1 0 0\nv 0 1 0\n  mtllib a.mtl \\\nf 1 2 3\nf 1 3 2\r\nmtllib\tb /x://\n";
  EXPECT_EQ(model::loadMesh({dir / "joined.obj"}).triangles.size(), 1u);
  std::filesystem::remove_all(dir);
}

TEST(Mesh, MoreTrianglesThanTheLimitIsAnError) {
  // 8 bytes a triangle: the limit is reachable within the file size limit.
  const auto file = std::filesystem::temp_directory_path() / "panelsim_mesh_many.obj";
  {
    std::ofstream out(file);
    out << "v 0 0 0\nv 1 0 0\nv 0 1 0\n";
    for (std::size_t i = 0; i <= model::kMaxMeshTriangles; ++i) out << "f 1 2 3\n";
  }
  EXPECT_EQ(message(file), file.string() + ": has 1000001 triangles, more than the 1000000 a mesh may have");
  std::filesystem::remove(file);
}

// assimp builds every face, line and point of an OBJ before the triangle count above: an OBJ is
// counted before assimp reads it, so a file within the size limit cannot take it gigabytes (64 MiB
// of "f 1 2 3" took 2.5 GB and 86 s) or minutes (a face of 2 million vertices, a 4 MB file).
TEST(Mesh, AnObjsFacesAreCountedBeforeAssimpBuildsThem) {
  const auto dir = std::filesystem::temp_directory_path() / "panelsim_mesh_counted";
  std::filesystem::create_directories(dir);
  const auto write = [&](const std::string& name, const std::string& body) {
    std::ofstream(dir / name) << "v 0 0 0\nv 1 0 0\nv 0 1 0\n" << body;
    return dir / name;
  };
  std::string big = "f 1 2";
  for (std::size_t i = 0; i < 2000000; ++i) big += " 3";
  const auto polygon = write("polygon.obj", "f 1 2 3\n" + big + "\n");
  EXPECT_EQ(message(polygon), polygon.string() + ":5: a face of 2000002 vertices, more than the 1000 a face may have");
  // Continued on the next lines with backslashes, it is one face, located at its first line.
  std::string continued = "f 1 2";
  for (std::size_t i = 0; i < 997; ++i) continued += " 3";
  const auto split = write("split.obj", continued + " \\\n 3 \\\n 3\n");
  EXPECT_EQ(message(split), split.string() + ":4: a face of 1001 vertices, more than the 1000 a face may have");
  // Points and line segments count with the triangles: assimp builds them too.
  std::string points = "f 1 2 3\n";
  for (std::size_t line = 0; line < 1000; ++line) {
    points += "p";
    for (std::size_t i = 0; i < 1000; ++i) points += " 1";
    points += "\n";
  }
  const auto many = write("points.obj", points);
  EXPECT_EQ(message(many), many.string() + ": has 1000001 triangles, line segments and points, more than the 1000000 a mesh may have");
  // A face at the limit loads: a disc of 1000 vertices, 998 triangles.
  std::ofstream disc(dir / "disc.obj");
  std::string face = "f";
  for (int i = 0; i < 1000; ++i) {
    disc << "v " << std::cos(2 * M_PI * i / 1000) << " " << std::sin(2 * M_PI * i / 1000) << " 0\n";
    face += " " + std::to_string(i + 1);
  }
  disc << face << "\n";
  disc.close();
  EXPECT_EQ(model::loadMesh({dir / "disc.obj"}).triangles.size(), 998u);
  std::filesystem::remove_all(dir);
}
