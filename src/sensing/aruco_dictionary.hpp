#pragma once
// The OpenCV ArUco dictionary a world file names (model::MarkerSpec::dictionary).
#include <opencv2/aruco/dictionary.hpp>

#include <cstdint>
#include <string>
#include <vector>

#include "model/world.hpp"

namespace panelsim::sensing {

// The dictionary of that name (the world loader has checked it is one OpenCV knows).
cv::Ptr<cv::aruco::Dictionary> arucoDictionary(const std::string& name);

// A marker's modules as printed, its black border included: side × side cells, row 0 along the
// marker's +y edge, column 0 at its −x edge (as the renderer maps the code onto the marker), 1
// for white. For pictures of the scene (the replay page).
struct MarkerModules {
  int side = 0;
  std::vector<std::uint8_t> white;  // row by row
};
MarkerModules markerModules(const model::MarkerSpec& marker);

// Checks every marker's id exists in its dictionary; an InputError at the marker's key if not.
void checkMarkerIds(const model::World& world);

}  // namespace panelsim::sensing
