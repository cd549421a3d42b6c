// Where world files are: the committed worlds (worlds/NAME.xml) by name, or any MJCF path.
#pragma once

#include <string>
#include <vector>

namespace ropras3::sim::world {

// The source tree this build was configured from (its worlds/, models/, bench/suites/), fixed
// at configure time. Only world_files.cc is compiled with that folder's name, so every other
// object is the same for a clone anywhere and the compiler cache reuses it.
const std::string& source_tree();

// The committed worlds' names (worlds/*.xml without the extension), sorted.
std::vector<std::string> committed_world_names();
// `name` itself when it is a file, else worlds/NAME.xml; throws std::invalid_argument listing
// the committed worlds when it is neither.
std::string resolve_world_file(const std::string& name);

}  // namespace ropras3::sim::world
