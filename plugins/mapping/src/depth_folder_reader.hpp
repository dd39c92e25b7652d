#pragma once
#include <filesystem>
#include <memory>
#include <optional>

#include "cellmap/types/depth.hpp"
#include "ray_tables.hpp"

namespace cellmap::mapping {

// A folder of depth PNGs with one camera-to-world pose per frame, in one of two layouts:
//  - Redwood / Open3D: `trajectory` (a `.log`: "i j n" line, then 4 rows) and the PNGs of the folder (or of its
//    `depth/` subfolder), sorted by name; entry with header i belongs to the i-th image.
//  - 7-Scenes (no trajectory): `frame-XXXXXX.depth.png` with its `frame-XXXXXX.pose.txt` beside it.
// Intrinsics come from a Redwood/Open3D `camera_primesense.json` when given, else from fx, fy, cx, cy.
struct DepthFolderOptions {
  std::filesystem::path folder;
  std::optional<std::filesystem::path> trajectory;
  std::optional<std::filesystem::path> intrinsics;
  Pinhole camera;  // read only without `intrinsics`
  double depth_scale = 0.001;
};

std::shared_ptr<DepthSequence> read_depth_folder(const DepthFolderOptions& options);

struct PinholeIntrinsics {
  int width = 0, height = 0;
  Pinhole camera;
};
// Open3D's PinholeCameraIntrinsic JSON: width, height and a column-major 3x3 `intrinsic_matrix`.
PinholeIntrinsics read_open3d_intrinsics(const std::filesystem::path& file);

}  // namespace cellmap::mapping
