#include <spdlog/spdlog.h>

#include "cloud_format.hpp"
#include "read_cloud_node.hpp"

namespace cellmap::io {

NodeSpec ReadCloudNode::spec() {
  return NodeSpec("io.read_cloud", "Reads a point cloud from " + cloud_format_names(false))
      .describe(cloud_reader_description())
      .output(kCloud, "the points, in file order");
}

void ReadCloudNode::params(ParamBinder& b) {
  b.input_path("path", path_).describe("cloud file");
  b.choice("format", format_, "auto", cloud_format_choices(false)).describe(cloud_auto_doc());
  b.choice("nan", drop_nan_, "drop", {{"drop", true}, {"reject", false}})
      .describe("what a point with a NaN or infinite coordinate does: drop (removed and counted in the "
                "nan_dropped metric; an organised cloud's holes are such points) or reject (the run fails "
                "naming the file and the point), as the filters' nan parameter");
  b.boolean("allow_empty", allow_empty_, false)
      .describe("true: a file with no points, or whose every point is dropped, gives an empty cloud and "
                "a warning; false: it is an error (a mapping pipeline has nothing to map)");
  b.string("frame", frame_, "map").describe("frame the points are in");
}

void ReadCloudNode::run(Context& ctx) {
  CloudReadOptions opt;
  opt.drop_nan = drop_nan_;
  opt.allow_empty = allow_empty_;
  opt.progress = [&ctx](double f) { ctx.progress(f); };
  CloudReadResult r = read_cloud_file(path_, format_, opt);
  r.cloud->frame = frame_;
  if (r.cloud->empty())
    ctx.log().warn("{}: no points ({} dropped as non-finite); continuing with an empty cloud (allow_empty)",
                   path_.string(), r.nan_dropped);
  ctx.metric("points", static_cast<std::int64_t>(r.cloud->size()));
  ctx.metric("format", cloud_format_metric(r));
  ctx.metric("file_type", r.file_type);
  ctx.metric("nan_dropped", static_cast<std::int64_t>(r.nan_dropped));
  ctx.output(kCloud, std::move(r.cloud));
}

}  // namespace cellmap::io
