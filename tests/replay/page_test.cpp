// The replay page in a real browser: Debian's headless Chromium opens the replay.html that
// `panelsim run` wrote (the CTest fixtures replay_run_*, tests/CMakeLists.txt) from the file
// system, driven by tests/replay/drive_page.mjs. The page must load with no console error and no
// network request, play, change as the trial goes on, draw the true arm where the true kinematics
// put it, and draw the ghost arm (the robot's belief) away from it only when the belief is wrong.
#include "replay/page.hpp"

#include <gtest/gtest.h>

#include <opencv2/imgcodecs.hpp>
#include <opencv2/imgproc.hpp>

#include <cstdio>
#include <filesystem>
#include <fstream>
#include <nlohmann/json.hpp>

#include "model/kinematics.hpp"

using namespace panelsim;

namespace {

const std::filesystem::path kRuns = PANELSIM_REPLAY_RUNS;  // the fixtures' run folders
const std::vector<std::string> kLinks{"part1", "part2", "part3", "part4_base"};

struct Probe {
  std::string name, arm, link;
  double time;
};

// Opens DIR/replay.html in the browser and takes the pictures; the driver's report.
nlohmann::json drive(const std::filesystem::path& dir, const std::vector<Probe>& probes, const std::filesystem::path& shots) {
  std::filesystem::remove_all(shots);
  std::filesystem::create_directories(shots);
  nlohmann::json list = nlohmann::json::array();
  for (const Probe& p : probes) list.push_back({{"name", p.name}, {"time", p.time}, {"arm", p.arm}, {"links", {p.link}}});
  const std::string command = "node '" + std::string(PANELSIM_SOURCE_DIR) + "/tests/replay/drive_page.mjs' '" + (dir / "replay.html").string() +
                              "' '" + shots.string() + "' '" + list.dump() + "'";
  FILE* pipe = popen(command.c_str(), "r");
  std::string out;
  char buffer[4096];
  std::size_t n;
  while (pipe && (n = fread(buffer, 1, sizeof buffer, pipe)) > 0) out.append(buffer, n);
  const int status = pipe ? pclose(pipe) : -1;
  EXPECT_EQ(status, 0) << command << "\n" << out;
  try {
    return nlohmann::json::parse(out);
  } catch (const nlohmann::json::exception&) {
    ADD_FAILURE() << "the driver printed no report: " << out;
    return nlohmann::json::object();
  }
}

std::shared_ptr<const model::World> tank(const std::vector<model::Override>& overrides = {}) {
  return model::loadWorld(std::string(PANELSIM_SOURCE_DIR) + "/worlds/tank.yaml", PANELSIM_SOURCE_DIR, overrides);
}

// The last recorded row at or before t: the frame the page shows for t.
const sim::TimeseriesRow& rowAt(const std::vector<sim::TimeseriesRow>& rows, double t) {
  std::size_t i = 0;
  while (i + 1 < rows.size() && rows[i + 1].time <= t + 1e-9) ++i;
  return rows[i];
}

// Where the true kinematics put a link's mesh in the page's picture: its triangles projected
// with the page's camera and filled.
cv::Mat projectedLink(const model::World& world, const sim::TimeseriesRow& row, const std::string& link, const nlohmann::json& camera) {
  std::vector<double> view = camera.at("view"), projection = camera.at("projection");
  const Eigen::Matrix4d V = Eigen::Map<const Eigen::Matrix4d>(view.data());  // three.js: column-major
  const Eigen::Matrix4d P = Eigen::Map<const Eigen::Matrix4d>(projection.data());
  const int width = camera.at("width"), height = camera.at("height");
  std::vector<core::Pose> bMl;
  model::linkPoses(world.arm, row.trueJoints, row.trueJaw, bMl);
  const int l = world.arm.linkIndex(link);
  const core::Pose wMl = row.wMa * world.spec.arm.aMb * bMl[l];
  cv::Mat mask = cv::Mat::zeros(height, width, CV_8U);
  constexpr int kShift = 4;  // subpixel vertices
  for (const model::LinkGeometry& g : world.arm.links[l].visuals) {
    std::vector<cv::Point> pixels;
    for (const core::Vec3& v : g.mesh.vertices) {
      const Eigen::Vector4d clip = P * V * (wMl * v).homogeneous();
      // WebGL's pixel i spans [i, i + 1]; OpenCV's is centred on i.
      const double x = (clip.x() / clip.w() + 1.0) / 2.0 * width - 0.5, y = (1.0 - clip.y() / clip.w()) / 2.0 * height - 0.5;
      pixels.emplace_back(static_cast<int>(std::lround(x * (1 << kShift))), static_cast<int>(std::lround(y * (1 << kShift))));
    }
    for (const auto& t : g.mesh.triangles) {
      const cv::Point triangle[3] = {pixels[t[0]], pixels[t[1]], pixels[t[2]]};
      cv::fillConvexPoly(mask, triangle, 3, cv::Scalar(255), cv::LINE_8, kShift);
    }
  }
  return mask;
}

cv::Mat drawnLink(const std::filesystem::path& png) {
  const cv::Mat grey = cv::imread(png.string(), cv::IMREAD_GRAYSCALE);
  EXPECT_FALSE(grey.empty()) << png;
  cv::Mat mask;
  if (!grey.empty()) cv::threshold(grey, mask, 127, 255, cv::THRESH_BINARY);
  return mask;
}

cv::Point2d centroid(const cv::Mat& mask) {
  const cv::Moments m = cv::moments(mask, true);
  return m.m00 > 0 ? cv::Point2d(m.m10 / m.m00, m.m01 / m.m00) : cv::Point2d(NAN, NAN);
}

double overlap(const cv::Mat& a, const cv::Mat& b) {  // intersection over union
  cv::Mat both, either;
  cv::bitwise_and(a, b, both);
  cv::bitwise_or(a, b, either);
  return static_cast<double>(cv::countNonZero(both)) / std::max(1, cv::countNonZero(either));
}

void expectCleanLoad(const nlohmann::json& report) {
  EXPECT_TRUE(report.value("errors", nlohmann::json::array()).empty()) << report.dump(2);
  EXPECT_TRUE(report.value("requests", nlohmann::json::array()).empty()) << "the page must work offline: " << report.dump(2);
  EXPECT_TRUE(report.value("played", false)) << report.dump(2);
}

}  // namespace

TEST(ReplayPage, ABothTaskRunLoadsCleanPlaysAndDrawsTheArmWhereTheTruthIs) {
  const std::filesystem::path dir = kRuns / "both";
  ASSERT_TRUE(std::filesystem::exists(dir / "replay.html")) << "the fixture replay_run_both makes it";
  EXPECT_LT(std::filesystem::file_size(dir / "replay.html"), 5u * 1000 * 1000);
  const auto world = tank();
  const std::vector<sim::TimeseriesRow> rows = sim::readTimeseries(dir / "timeseries.csv", world->arm);
  // Mid-valve, the arm out at the panel, and mid-hot-stab.
  std::vector<Probe> probes;
  for (const double t : {rows.back().time * 0.2, rows.back().time * 0.7})
    for (const std::string& link : kLinks) probes.push_back({link + "_" + std::to_string(static_cast<int>(t)), "true", link, t});
  const auto shots = std::filesystem::path(PANELSIM_REPLAY_RUNS) / "shots_both";
  const nlohmann::json report = drive(dir, probes, shots);
  expectCleanLoad(report);
  EXPECT_EQ(report.value("frames", 0), static_cast<int>(rows.size()));

  // The page changes as the trial goes on.
  const cv::Mat t0 = cv::imread((shots / "t0.png").string()), mid = cv::imread((shots / "mid.png").string());
  ASSERT_FALSE(t0.empty());
  ASSERT_EQ(t0.size(), mid.size());
  cv::Mat difference;
  cv::absdiff(t0, mid, difference);
  cv::cvtColor(difference, difference, cv::COLOR_BGR2GRAY);
  EXPECT_GT(cv::countNonZero(difference > 30), 2000) << "t = 0 and mid-trial look the same";

  // Each link's pixels where the true kinematics project its mesh with the page's camera.
  for (const Probe& p : probes) {
    const cv::Mat drawn = drawnLink(shots / ("probe_" + p.name + ".png"));
    const cv::Mat expected = projectedLink(*world, rowAt(rows, p.time), p.link, report.at("camera"));
    ASSERT_GT(cv::countNonZero(expected), 200) << p.name << ": the link should be in view";
    const cv::Point2d a = centroid(drawn), b = centroid(expected);
    std::printf("%-16s drawn %.2f px from the truth's projection, overlap %.3f\n", p.name.c_str(), cv::norm(a - b), overlap(drawn, expected));
    EXPECT_LT(cv::norm(a - b), 1.0) << p.name << ": drawn at " << a << ", the truth projects to " << b;
    EXPECT_GT(overlap(drawn, expected), 0.9) << p.name;
  }
}

namespace {

// How far (px) the ghost's links are drawn from the true ones, link by link, at mid-trial.
std::vector<double> ghostOffsets(const std::string& run) {
  const std::filesystem::path dir = kRuns / run;
  EXPECT_TRUE(std::filesystem::exists(dir / "replay.html")) << "the fixture replay_run_" << run << " makes it";
  const auto world = tank();
  const std::vector<sim::TimeseriesRow> rows = sim::readTimeseries(dir / "timeseries.csv", world->arm);
  const double t = rows.back().time / 2;
  std::vector<Probe> probes;
  for (const std::string& link : kLinks) {
    probes.push_back({"true_" + link, "true", link, t});
    probes.push_back({"ghost_" + link, "ghost", link, t});
  }
  const auto shots = kRuns / ("shots_" + run);
  const nlohmann::json report = drive(dir, probes, shots);
  expectCleanLoad(report);
  std::vector<double> offsets;
  for (const std::string& link : kLinks) {
    const cv::Point2d a = centroid(drawnLink(shots / ("probe_true_" + link + ".png")));
    const cv::Point2d b = centroid(drawnLink(shots / ("probe_ghost_" + link + ".png")));
    offsets.push_back(cv::norm(a - b));
    std::printf("%s %-10s ghost %.2f px from the true arm\n", run.c_str(), link.c_str(), offsets.back());
  }
  return offsets;
}

}  // namespace

TEST(ReplayPage, TheGhostArmLiesOnTheTrueArmWhenTheEncodersAreRight) {
  // --no-vkc: the belief is the encoders' reading, which without offset or noise is the truth.
  for (const double d : ghostOffsets("calibrated")) EXPECT_LT(d, 0.5);
}

TEST(ReplayPage, TheGhostArmDepartsFromTheTrueArmWhenTheEncodersAreOff) {
  // Every joint's encoder 5° off and no visual controller to correct it: the belief is wrong.
  const std::vector<double> offsets = ghostOffsets("miscalibrated");
  EXPECT_GT(offsets.back(), 15.0);  // the wrist, at the end of the chain
  for (std::size_t i = 1; i < offsets.size(); ++i) EXPECT_GT(offsets[i], 3.0) << kLinks[i];
}
