#include "model/mesh.hpp"

#include <gtest/gtest.h>

#include <fstream>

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

TEST(Mesh, LoadErrorsNameTheFileAndTheReason) {
  const auto dir = std::filesystem::temp_directory_path();
  std::ofstream(dir / "panelsim_bad.obj") << "this is not an obj file\nv 1 2\nf 1 2 3\n";
  std::ofstream(dir / "panelsim_mesh.osg") << "osg";
  const auto message = [](const std::filesystem::path& p) {
    try {
      model::loadMesh({p});
    } catch (const core::InputError& e) {
      return std::string(e.what());
    }
    return std::string();
  };
  EXPECT_NE(message(dir / "absent.obj").find("absent.obj: mesh file not found"), std::string::npos);
  EXPECT_NE(message(dir / "panelsim_mesh.osg").find("unsupported mesh format '.osg'"), std::string::npos);
  const std::string bad = message(dir / "panelsim_bad.obj");
  EXPECT_NE(bad.find("panelsim_bad.obj"), std::string::npos) << bad;
}
