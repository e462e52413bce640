#include "replay/frames.hpp"

#include <charconv>
#include <cmath>
#include <map>

#include "replay/scene.hpp"

namespace panelsim::replay {
namespace {

constexpr double kMs = 1e-3, kAngle = 1e-4, kLength = 1e-4, kQuaternion = 1e-5, kAmps = 1e-3, kSpeed = 1e-3;

void appendInteger(std::string& out, long long v) {
  char buffer[24];
  const auto [end, ec] = std::to_chars(buffer, buffer + sizeof buffer, v);
  out.append(buffer, end);
}

// Seven columns of a pose: position, then a quaternion whose sign follows its predecessor's.
class PoseColumns {
 public:
  PoseColumns() {
    for (int k = 0; k < 3; ++k) columns_.emplace_back(kLength);
    for (int k = 0; k < 4; ++k) columns_.emplace_back(kQuaternion);
  }
  void add(const core::Pose& M) {
    Eigen::Quaterniond q(M.linear());
    if (q.coeffs().dot(last_.coeffs()) < 0) q.coeffs() *= -1.0;
    last_ = q;
    for (int k = 0; k < 3; ++k) columns_[k].add(M.translation()[k]);
    columns_[3].add(q.x());
    columns_[4].add(q.y());
    columns_[5].add(q.z());
    columns_[6].add(q.w());
  }
  std::string json() const {
    std::string out = "[";
    for (std::size_t k = 0; k < columns_.size(); ++k) out += (k ? "," : "") + columns_[k].json();
    return out + "]";
  }

 private:
  std::vector<DeltaColumn> columns_;
  Eigen::Quaterniond last_ = Eigen::Quaterniond::Identity();
};

std::string vectorColumns(const std::vector<DeltaColumn>& columns) {
  std::string out = "[";
  for (std::size_t k = 0; k < columns.size(); ++k) out += (k ? "," : "") + columns[k].json();
  return out + "]";
}

}  // namespace

void DeltaColumn::add(double value) {
  const long long v = std::llround(value / unit_);
  if (!started_) {
    appendInteger(data_, v);
    started_ = true;
  } else if (v == last_) {
    ++zeros_;
  } else {
    flushZeros();
    data_ += ',';
    appendInteger(data_, v - last_);
  }
  last_ = v;
}

void DeltaColumn::flushZeros() {
  if (zeros_ == 1) data_ += ",0";
  else if (zeros_ > 1) {
    data_ += ",z";
    appendInteger(data_, zeros_);
  }
  zeros_ = 0;
}

std::string DeltaColumn::json() const {
  DeltaColumn done = *this;
  done.flushZeros();
  char unit[32];
  std::snprintf(unit, sizeof unit, "%g", unit_);
  return std::string("{\"unit\":") + unit + ",\"data\":\"" + done.data_ + "\"}";
}

std::string framesJson(const model::World& world, const std::vector<sim::TimeseriesRow>& rows) {
  const int dof = world.arm.dof();
  DeltaColumn time(kMs), phase(1.0), jawTrue(kAngle), jawEstimated(kAngle), valve(kAngle), wristCurrent(kAmps), eeError(kLength),
      grasp(1.0), detections(1.0), depth(kLength);
  std::vector<DeltaColumn> qTrue(dof, DeltaColumn(kAngle)), qEstimated(dof, DeltaColumn(kAngle)), water(3, DeltaColumn(kSpeed));
  PoseColumns vehicle, connector;
  // Phases as indices into a table of (task, phase) names.
  std::map<std::pair<std::string, std::string>, int> phaseIndex;
  std::string phaseNames = "[";
  std::string objectEvents = "[", targetEvents = "[";
  for (std::size_t i = 0; i < rows.size(); ++i) {
    const sim::TimeseriesRow& r = rows[i];
    time.add(r.time);
    const auto key = std::make_pair(r.robot.task, r.robot.phase);
    auto found = phaseIndex.find(key);
    if (found == phaseIndex.end()) {
      found = phaseIndex.emplace(key, static_cast<int>(phaseIndex.size())).first;
      phaseNames += std::string(phaseNames.size() > 1 ? "," : "") + nlohmann::json::array({key.first, key.second}).dump();
    }
    phase.add(found->second);
    for (int k = 0; k < dof; ++k) {
      qTrue[k].add(r.trueJoints[k]);
      qEstimated[k].add(k < r.robot.estimatedJoints.size() ? r.robot.estimatedJoints[k] : 0.0);
    }
    jawTrue.add(r.trueJaw);
    jawEstimated.add(r.robot.estimatedJaw);
    vehicle.add(r.wMa);
    connector.add(r.wMh);
    valve.add(r.valveAngle);
    depth.add(r.connectorDepth);
    for (int k = 0; k < 3; ++k) water[k].add(r.waterVelocity[k]);
    wristCurrent.add(r.wristCurrent);
    eeError.add(r.eeError);
    grasp.add(static_cast<int>(r.grasp));
    detections.add(r.detections);
    const sim::Telemetry* before = i ? &rows[i - 1].robot : nullptr;
    if (!before || before->bMo.has_value() != r.robot.bMo.has_value() || (r.robot.bMo && r.robot.bMo->matrix() != before->bMo->matrix())) {
      objectEvents += std::string(objectEvents.size() > 1 ? "," : "") + "[" + std::to_string(i) + "," +
                      (r.robot.bMo ? poseJson(*r.robot.bMo).dump() : "null") + "]";
    }
    if (!before || before->target.has_value() != r.robot.target.has_value() || (r.robot.target && *r.robot.target != *before->target)) {
      std::string value = "null";
      if (r.robot.target) value = nlohmann::json::array({r.robot.target->x(), r.robot.target->y(), r.robot.target->z()}).dump();
      targetEvents += std::string(targetEvents.size() > 1 ? "," : "") + "[" + std::to_string(i) + "," + value + "]";
    }
  }
  std::string out = "{\"count\":" + std::to_string(rows.size());
  out += ",\"phases\":" + phaseNames + "]";
  out += ",\"time\":" + time.json() + ",\"phase\":" + phase.json();
  out += ",\"q_true\":" + vectorColumns(qTrue) + ",\"q_est\":" + vectorColumns(qEstimated);
  out += ",\"jaw_true\":" + jawTrue.json() + ",\"jaw_est\":" + jawEstimated.json();
  out += ",\"vehicle\":" + vehicle.json() + ",\"connector\":" + connector.json();
  out += ",\"valve_angle\":" + valve.json() + ",\"connector_depth\":" + depth.json() + ",\"water\":" + vectorColumns(water);
  out += ",\"wrist_current\":" + wristCurrent.json() + ",\"ee_error\":" + eeError.json();
  out += ",\"grasp\":" + grasp.json() + ",\"detections\":" + detections.json();
  out += ",\"believed_object\":" + objectEvents + "],\"target\":" + targetEvents + "]}";
  return out;
}

}  // namespace panelsim::replay
