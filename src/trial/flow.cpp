#include "trial/flow.hpp"

#include "core/error.hpp"

namespace panelsim::trial {

std::vector<model::Override> flowOverrides(const std::string& flow) {
  if (flow == "project") return {};
  if (flow == "paper") {
    return {{"controller.approach", "direct"},
            {"controller.valve_stop", "position"},
            {"controller.relocate_socket", "false"},
            {"controller.track_object", "true"}};
  }
  throw core::InputError({}, "flow", "'" + flow + "' is not one of: project, paper");
}

}  // namespace panelsim::trial
