#include "planning/link_kinematics.hpp"

#include <gtest/gtest.h>

#include "model/kinematics.hpp"
#include "planning/support.hpp"

using namespace panelsim;

TEST(LinkKinematics, AgreesWithTheModelsLinkPoses) {
  const model::ArmModel& arm = test::tankModel()->arm();
  const planning::LinkKinematics fast(arm);
  core::RandomStream rng(7, "link kinematics");
  std::vector<core::Pose> reference;
  std::array<core::Pose, planning::kMaxLinks> compiled;
  for (int k = 0; k < 500; ++k) {
    const model::JointVector q = test::randomJoints(arm, rng);
    const double jaw = rng.uniform(-0.05, 1.3);
    model::linkPoses(arm, q, jaw, reference);
    fast.compute(q, jaw, compiled.data());
    for (std::size_t l = 0; l < arm.links.size(); ++l) {
      EXPECT_LT((compiled[l].matrix() - reference[l].matrix()).cwiseAbs().maxCoeff(), 1e-12) << arm.links[l].name;
    }
  }
}
