#include <gtest/gtest.h>

#include "suggest.hpp"
#include "cellmap/params.hpp"

using namespace cellmap;

TEST(Params, DefaultsConversionsAndUnread) {
  std::vector<ParamSpec> specs = {ParamSpec::real("leaf", 0.01), ParamSpec::integer("k", 9),
                                  ParamSpec::string("mode", "centroid"), ParamSpec::real("unused", 1)};
  Params p(&specs, {{"k", ParamValue(std::int64_t(12))}, {"unused", ParamValue(2.0)}});
  EXPECT_DOUBLE_EQ(p.get<double>("leaf"), 0.01);
  EXPECT_EQ(p.get<int>("k"), 12);
  EXPECT_FLOAT_EQ(p.get<float>("k"), 12.f);
  EXPECT_EQ(p.get<std::string>("mode"), "centroid");
  EXPECT_EQ(p.unread(), std::vector<std::string>{"unused"});
  EXPECT_THROW(p.get<std::string>("k"), ParamError);
  EXPECT_THROW(p.get<double>("nope"), ParamError);
}

TEST(Params, RequiredWithoutValueThrows) {
  std::vector<ParamSpec> specs = {ParamSpec::input_path("path")};
  Params p(&specs, {});
  EXPECT_FALSE(p.has("path"));
  EXPECT_THROW(p.get<std::filesystem::path>("path"), ParamError);
}

TEST(Suggest, ClosestWithinDistance) {
  EXPECT_EQ(cellmap::engine::did_you_mean("filter.voxel_grd", {"filter.voxel_grid", "io.read_cloud"}),
            " (did you mean 'filter.voxel_grid'?)");
  EXPECT_EQ(cellmap::engine::did_you_mean("zzz", {"filter.voxel_grid"}), "");
}
