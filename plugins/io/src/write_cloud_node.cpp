#include <spdlog/spdlog.h>

#include <filesystem>

#include "cloud_format.hpp"
#include "write_cloud_node.hpp"

namespace cellmap::io {

NodeSpec WriteCloudNode::spec() {
  return NodeSpec("io.write_cloud", "Writes a point cloud as " + cloud_format_names(true))
      .describe(cloud_writer_description())
      .input(kCloud, "the points to write");
}

void WriteCloudNode::params(ParamBinder& b) {
  b.output_path("path", path_).describe("output file")
      .check([this] { return resolved_format() != nullptr; }, [this] {
        return "cannot tell the cloud format from '" + path_.filename().string() + "' (" +
               cloud_format_extensions(true) + "); set `format`";
      });
  b.choice("format", format_, "auto", cloud_format_choices(true)).describe("auto: by extension");
  // A format without encodings (XYZ): a set `encoding` stays unread and the engine reports it.
  b.choice("encoding", encoding_, "binary", cloud_encodings())
      .describe(cloud_encodings_doc())
      .when([this] { return !resolved_format() || !resolved_format()->encodings.empty(); })
      .check([this] { return !resolved_format() || cloud_encoding_refusal(*resolved_format(), encoding_).empty(); },
             [this] { return cloud_encoding_refusal(*resolved_format(), encoding_); });
}

// nullptr when neither `format` nor the path's extension names a format that writes (the path's check says so).
const CloudFormat* WriteCloudNode::resolved_format() const { return resolve_cloud_format(path_, format_, true); }

void WriteCloudNode::initialize() { format_ = resolved_format()->name; }

void WriteCloudNode::run(Context& ctx) {
  const auto cloud = ctx.input(kCloud);
  // An empty cloud is legitimate here (a crop that keeps nothing), but rarely what the author meant.
  if (cloud->empty()) ctx.log().warn("{}: writing an empty cloud", path_.string());
  const std::filesystem::path tmp = ctx.stage_file(path_);
  write_cloud_file(*cloud, tmp, format_, encoding_, path_);
  ctx.metric("points", static_cast<std::int64_t>(cloud->size()));
  ctx.metric("bytes", static_cast<std::int64_t>(std::filesystem::file_size(tmp)));
}

}  // namespace cellmap::io
