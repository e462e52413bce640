#include "sensing/aruco_dictionary.hpp"

#include <opencv2/aruco.hpp>

#include <stdexcept>

#include "core/error.hpp"

namespace panelsim::sensing {

cv::Ptr<cv::aruco::Dictionary> arucoDictionary(const std::string& name) {
  static const std::pair<const char*, cv::aruco::PREDEFINED_DICTIONARY_NAME> names[] = {
      {"DICT_4X4_50", cv::aruco::DICT_4X4_50}, {"DICT_4X4_100", cv::aruco::DICT_4X4_100}, {"DICT_5X5_50", cv::aruco::DICT_5X5_50},
      {"DICT_6X6_50", cv::aruco::DICT_6X6_50}, {"DICT_ARUCO_ORIGINAL", cv::aruco::DICT_ARUCO_ORIGINAL}};
  for (const auto& [n, d] : names)
    if (name == n) return cv::aruco::getPredefinedDictionary(d);
  throw std::invalid_argument("unknown ArUco dictionary " + name);  // the world loader rejects it first
}

MarkerModules markerModules(const model::MarkerSpec& marker) {
  const cv::Ptr<cv::aruco::Dictionary> dictionary = arucoDictionary(marker.dictionary);
  MarkerModules out;
  out.side = dictionary->markerSize + 2;
  cv::Mat code;
  cv::aruco::drawMarker(dictionary, marker.id, out.side, code, 1);  // one pixel per module
  for (int r = 0; r < out.side; ++r)
    for (int c = 0; c < out.side; ++c) out.white.push_back(code.at<std::uint8_t>(r, c) > 127 ? 1 : 0);
  return out;
}

void checkMarkerIds(const model::World& world) {
  for (const auto& m : world.spec.markers) {
    const int codes = arucoDictionary(m.dictionary)->bytesList.rows;
    if (m.id >= codes) {
      throw core::InputError({world.spec.source.string(), 0}, "markers." + m.name + ".id",
                             std::to_string(m.id) + " is not in " + m.dictionary + " (ids 0 to " + std::to_string(codes - 1) + ")");
    }
  }
}

}  // namespace panelsim::sensing
