#pragma once
#include <gmock/gmock.h>
#include <gtest/gtest.h>

#include <filesystem>
#include <fstream>
#include <string>
#include <vector>

#include "executor.hpp"
#include "graph.hpp"
#include "plan.hpp"
#include "test_nodes.hpp"

namespace cellmap::testing {

// A scratch folder with graph files, an engine registry holding the test nodes, and helpers to load and plan.
class Harness : public ::testing::Test {
 protected:
  void SetUp() override {
    dir = std::filesystem::temp_directory_path() /
          ("cellmap-test-" + std::to_string(::getpid()) + "-" + ::testing::UnitTest::GetInstance()->current_test_info()->name());
    std::filesystem::remove_all(dir);
    std::filesystem::create_directories(dir);
    register_test_nodes(reg);
  }
  void TearDown() override { std::filesystem::remove_all(dir); }

  std::filesystem::path write(const std::string& name, const std::string& text) {
    auto p = dir / name;
    std::filesystem::create_directories(p.parent_path());
    std::ofstream(p) << text;
    return p;
  }
  // Diagnostics of loading and planning `name`, with the scratch folder stripped from paths.
  std::vector<std::string> errors(const std::string& name, std::vector<engine::Override> sets = {}) {
    engine::Diagnostics d;
    auto g = engine::load_graph(dir / name, sets, d);
    if (d.empty()) plan = engine::make_plan(std::move(g), reg, {dir / "out", true}, d);
    std::vector<std::string> out;
    for (auto l : d.lines()) {
      for (auto pos = l.find(dir.string() + "/"); pos != std::string::npos; pos = l.find(dir.string() + "/"))
        l.erase(pos, dir.string().size() + 1);
      out.push_back(l);
    }
    return out;
  }

  std::filesystem::path dir;
  engine::EngineRegistry reg;
  std::unique_ptr<engine::Plan> plan;
};

}  // namespace cellmap::testing
