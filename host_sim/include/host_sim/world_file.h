// World files (JSON) -> World. The reader is also the checker: it stops at the first problem and
// reports it as "FILE:LINE: FIELD: reason" (FIELD is a path such as objects[3].pos_mm). Unknown
// fields are problems too, so a misspelt key is not silently ignored. The format is described in
// docs/simulator.md; the shipped scenarios are host_sim/scenarios/*.json.
#ifndef AIBO_HOST_SIM_WORLD_FILE_H
#define AIBO_HOST_SIM_WORLD_FILE_H

#include <string>

#include "host_sim/world.h"

namespace aibo::sim {

// Largest world file read (bytes): the shipped scenarios are a few kilobytes.
inline constexpr long kMaxWorldFileBytes = 4L * 1024 * 1024;

bool load_world_text(const std::string& text, const std::string& file_name, World* out,
                     std::string* error);
bool load_world_file(const std::string& path, World* out, std::string* error);

// Shipped scenario names and where they live below a source tree's host_sim/scenarios.
bool is_scenario_name(const std::string& name);
std::string scenario_path(const std::string& scenario_dir, const std::string& name);

}  // namespace aibo::sim

#endif
