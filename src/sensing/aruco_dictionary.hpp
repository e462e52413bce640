#pragma once
// The OpenCV ArUco dictionary a world file names (model::MarkerSpec::dictionary).
#include <opencv2/aruco/dictionary.hpp>

#include <string>

#include "model/world.hpp"

namespace panelsim::sensing {

// The dictionary of that name (the world loader has checked it is one OpenCV knows).
cv::Ptr<cv::aruco::Dictionary> arucoDictionary(const std::string& name);

// Checks every marker's id exists in its dictionary; an InputError at the marker's key if not.
void checkMarkerIds(const model::World& world);

}  // namespace panelsim::sensing
