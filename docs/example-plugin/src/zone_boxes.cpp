#include "zone_boxes.hpp"

#include "cellmap/yaml_reader.hpp"

namespace example {

std::vector<ZoneBox> read_zone_boxes(const std::string& file) {
  const cellmap::YamlReader r{file};
  const YAML::Node zones = r.required(r.load(), "zones", "the zone file");
  if (!zones.IsSequence()) r.fail(zones, "zones must be a list");
  std::vector<ZoneBox> boxes;
  for (const auto& z : zones) {
    if (r.str_at(z, "shape", "zone") != "box") continue;
    boxes.push_back({r.str_at(z, "name", "zone"), r.vec3(r.required(z, "size", "box zone"), "size")});
  }
  return boxes;
}

}  // namespace example
