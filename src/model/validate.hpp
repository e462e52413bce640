#pragma once
// Checking a world spec, whoever wrote it: every number key's bound (model/world_keys) and every
// rule between keys. A world file is read into a spec and then checked here, as is a spec built
// in code, before either is compiled into a World (compileWorld and loadWorld call it).
#include <map>
#include <string>

#include "core/error.hpp"
#include "model/world_spec.hpp"

namespace panelsim::model {

// Where a file wrote each key of a spec and each mapping on the way ("panel.valve.mass",
// "panel.valve"), by key path: what locates a check of the spec at a line of the file.
using KeyLocations = std::map<std::string, core::SourceLocation>;

// Throws core::InputError at the first key that breaks a bound or a rule: "key.path: reason" for
// a spec built in code ("vehicle.mass: must be > 0, got -1"), "file:line: key.path: reason" with
// the locations its reader recorded (a key the file left out: the line of its nearest mapping).
// Rules that need the arm's URDF (per-joint list lengths, link names, joint limits) are checked
// when the spec is compiled.
void validate(const WorldSpec& spec, const KeyLocations& where = {});

}  // namespace panelsim::model
