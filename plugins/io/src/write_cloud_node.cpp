#include <spdlog/spdlog.h>

#include <filesystem>

#include "formats.hpp"
#include "write_cloud_node.hpp"

namespace cellmap::io {

NodeSpec WriteCloudNode::spec() {
  return NodeSpec("io.write_cloud", "Writes a point cloud as PCD, PLY or XYZ")
      .describe("Normals and colours are written when the cloud has them (PCD fields normal_x.. and a "
                "float-packed rgb as PCL writes it; PLY nx.. and uchar red/green/blue). XYZ holds positions only. "
                "The file appears only when the whole run succeeds.")
      .input<PointCloud>("cloud", "the points to write");
}

void WriteCloudNode::params(ParamBinder& b) {
  b.output_path("path", path_).describe("output file")
      .check([this] { return !resolved_format().empty(); }, [this] {
        return "cannot tell the cloud format from '" + path_.filename().string() + "' (.pcd, .ply, .xyz); set `format`";
      });
  b.choice("format", format_, "auto", {"auto", "pcd", "ply", "xyz"}).describe("auto: by extension");
  // XYZ has no encodings: a set `encoding` stays unread and the engine reports it.
  b.choice("encoding", encoding_, "binary", {"binary", "ascii", "binary_compressed"})
      .describe("PCD: all three; PLY: binary (little endian) or ascii; not read for XYZ")
      .when([this] { return resolved_format() != "xyz"; })
      .check([this] { return !(resolved_format() == "ply" && encoding_ == "binary_compressed"); },
             "PLY has no binary_compressed encoding; use binary or ascii");
}

std::string WriteCloudNode::resolved_format() const {
  return resolve_format(path_, format_, {"pcd", "ply", "xyz"});
}

void WriteCloudNode::initialize() { format_ = resolved_format(); }

void WriteCloudNode::run(Context& ctx) {
  const auto cloud = ctx.input<PointCloud>("cloud");
  // An empty cloud is legitimate here (a crop that keeps nothing), but rarely what the author meant.
  if (cloud->empty()) ctx.log().warn("{}: writing an empty cloud", path_.string());
  const std::filesystem::path tmp = ctx.stage_file(path_);
  write_cloud_file(*cloud, tmp, format_, encoding_, path_);
  ctx.metric("points", static_cast<std::int64_t>(cloud->size()));
  ctx.metric("bytes", static_cast<std::int64_t>(std::filesystem::file_size(tmp)));
}

}  // namespace cellmap::io
