#include "capture_node.hpp"
#include "cellmap/plugin.hpp"
#include "replay_node.hpp"
#include "stream_node.hpp"
#include "surfaces_node.hpp"

CELLMAP_PLUGIN("hl2ss", "0.1.0", "HoloLens 2 streams over hl2ss: capture a live stream, replay a recording") {
  using namespace cellmap::hl2ss;
  registry.add<CaptureNode>();
  registry.add<ReplayNode>();
  registry.add<SurfacesNode>();
  registry.add<StreamNode>();
}
