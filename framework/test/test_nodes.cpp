#include "test_nodes.hpp"

#include <chrono>
#include <thread>

namespace cellmap::testing {

NodeSpec Line::spec() {
  return NodeSpec("test.line", "points on a line")
      .output(kCloud, "the points")
      .param(ParamSpec::integer("n", 10).range(0, 1e9).describe("point count"))
      .param(ParamSpec::real("step", 0.01).range(0, 10).with_unit("m").describe("spacing"));
}
Line::Line(const Params& p) : n(p.get<std::int64_t>("n")), step(p.get<double>("step")) {}
void Line::run(Context& ctx) {
  auto c = std::make_shared<PointCloud>();
  c->points.resize(static_cast<std::size_t>(n));
  for (std::int64_t i = 0; i < n; ++i) c->points[i] = Eigen::Vector3f(float(i * step), 0, 0);
  ctx.metric("points", n);
  ctx.output(kCloud, std::move(c));
}

double sum_x(const PointCloud& c) {
  double s = 0;
  for (const auto& p : c.points) s += p.x();
  return s;
}

NodeSpec SumX::spec() {
  return NodeSpec("test.sum_x", "sum of x, cloud passed through")
      .input(kCloud, "in")
      .output(kCloudOut, "the same cloud");
}
void SumX::run(Context& ctx) {
  auto c = ctx.input(kCloud);
  ctx.metric("sum_x", sum_x(*c));
  ctx.output(kCloudOut, c);
}

NodeSpec WriteCount::spec() {
  return NodeSpec("test.write_count", "writes the point count to a text file")
      .input(kCloud, "in")
      .param(ParamSpec::output_path("path", "count.txt").describe("file"))
      .param(ParamSpec::boolean("fail", false).describe("throw after writing"));
}
WriteCount::WriteCount(const Params& p) : path(p.get<std::filesystem::path>("path")), fail(p.get<bool>("fail")) {}
void WriteCount::run(Context& ctx) {
  auto c = ctx.input(kCloud);
  std::ofstream(ctx.stage_file(path)) << c->size() << "\n";
  if (fail) throw Error("asked to fail");
}

std::atomic<int> Rendezvous::arrived{0};
NodeSpec Rendezvous::spec() {
  return NodeSpec("test.rendezvous", "waits for its peers")
      .input(kCloud, "in")
      .output(kCloudOut, "out")
      .param(ParamSpec::integer("peers", 2).range(1, 64).describe("how many must run at once"))
      .param(ParamSpec::integer("timeout_ms", 5000).range(1, 60000).with_unit("ms").describe("give up after"));
}
Rendezvous::Rendezvous(const Params& p) : peers(p.get<int>("peers")), timeout_ms(p.get<int>("timeout_ms")) {}
void Rendezvous::run(Context& ctx) {
  ++arrived;
  const auto deadline = std::chrono::steady_clock::now() + std::chrono::milliseconds(timeout_ms);
  while (arrived.load() < peers) {
    if (std::chrono::steady_clock::now() > deadline) throw Error("peers never ran at the same time");
    std::this_thread::sleep_for(std::chrono::milliseconds(1));
  }
  ctx.output(kCloudOut, ctx.input(kCloud));
}

NodeSpec Conditional::spec() {
  return NodeSpec("test.conditional", "reads b only when use_b")
      .param(ParamSpec::boolean("use_b", false).describe("read b"))
      .param(ParamSpec::real("a", 1).describe("always read"))
      .param(ParamSpec::real("b", 1).describe("read when use_b"));
}
Conditional::Conditional(const Params& p) {
  p.get<double>("a");
  if (p.get<bool>("use_b")) p.get<double>("b");
  if (p.get<double>("a") < 0) throw ParamError("a", "a must not be negative when b is unused");
}
void Conditional::run(Context&) {}

void register_test_nodes(engine::EngineRegistry& r) {
  r.add<Line>();
  r.add<SumX>();
  r.add<WriteCount>();
  r.add<Rendezvous>();
  r.add<Conditional>();
}

}  // namespace cellmap::testing
