#include <spdlog/spdlog.h>

#include "formats.hpp"
#include "read_cloud_node.hpp"

namespace cellmap::io {

NodeSpec ReadCloudNode::spec() {
  return NodeSpec("io.read_cloud", "Reads a point cloud from PCD, PLY, XYZ, OBJ or STL")
      .describe("PCD v0.7/v.5 (ascii, binary, binary_compressed), PLY (ascii, binary little/big endian), XYZ "
                "text, and the vertices of OBJ/STL meshes. Normals and colours are kept when the file has them. "
                "Organized clouds' NaN points are dropped and counted, or refused.")
      .output<PointCloud>("cloud", "the points, in file order");
}

void ReadCloudNode::params(ParamBinder& b) {
  b.input_path("path", path_).describe("cloud file");
  b.choice("format", format_, "auto", {"auto", "pcd", "ply", "xyz", "obj", "stl", "e57"})
      .describe("file format; auto: by extension (.txt/.pts/.asc read as xyz)");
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
  ctx.metric("format", r.encoding == "ascii" && r.file_type != "pcd" && r.file_type != "ply" ? r.file_type : r.encoding);
  ctx.metric("file_type", r.file_type);
  ctx.metric("nan_dropped", static_cast<std::int64_t>(r.nan_dropped));
  ctx.output("cloud", std::move(r.cloud));
}

}  // namespace cellmap::io
