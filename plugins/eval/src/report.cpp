#include "report.hpp"

#include <fmt/format.h>

#include <algorithm>
#include <cmath>
#include <fstream>
#include <optional>
#include <sstream>

#include "cellmap/error.hpp"

namespace cellmap::eval {

namespace {

// The paper's figures (Puljiz et al., Tables III, IV, V): the laser scan against the HoloLens map.
struct PaperColumn {
  const char* name;
  double mean, hausdorff, p10, p25, p50, p75, p90;
};
constexpr PaperColumn kPaper[] = {
    {"paper: no ICP, raw", 0.040128, 1.052818, 0.00591, 0.01177, 0.02192, 0.04105, 0.06447},
    {"paper: ICP, raw", 0.040742, 1.054748, 0.00629, 0.01254, 0.02503, 0.04573, 0.06994},
    {"paper: no ICP, post-processed", 0.061583, 1.172284, 0.00588, 0.01135, 0.02150, 0.03673, 0.05275},
    {"paper: ICP, post-processed", 0.062344, 1.169257, 0.00513, 0.01099, 0.02582, 0.04183, 0.06057},
};
constexpr double kPaperFp = 61.33, kPaperFpSd = 14.48, kPaperFn = 9.58, kPaperFnSd = 3.99;

const nlohmann::json* metric(const RunSummary& r, const std::string& key) {
  const auto& m = r.report["metrics"];
  auto it = m.find(key);
  return it == m.end() ? nullptr : &*it;
}

std::string num(const RunSummary& r, const std::string& key, const char* f = "{:.4f}") {
  const auto* v = metric(r, key);
  if (!v || !v->is_number()) return "–";
  return fmt::format(fmt::runtime(f), v->get<double>());
}

std::string slug(const std::string& s) {
  std::string o;
  for (char c : s) o += std::isalnum(static_cast<unsigned char>(c)) ? c : '_';
  return o;
}

std::string bar_svg(const std::vector<std::pair<std::string, double>>& bars, const std::string& title,
                    const std::string& unit) {
  const int w = 720, row = 18, left = 300, top = 30;
  const int h = top + row * static_cast<int>(bars.size()) + 20;
  double mx = 1e-12;
  for (const auto& b : bars) mx = std::max(mx, b.second);
  std::ostringstream s;
  s << fmt::format("<svg xmlns=\"http://www.w3.org/2000/svg\" width=\"{}\" height=\"{}\" font-family=\"sans-serif\" "
                   "font-size=\"11\">\n<text x=\"4\" y=\"16\" font-size=\"13\">{}</text>\n", w, h, title);
  for (std::size_t i = 0; i < bars.size(); ++i) {
    const double y = top + row * static_cast<double>(i);
    const double len = (w - left - 80) * bars[i].second / mx;
    s << fmt::format("<text x=\"{}\" y=\"{:.0f}\" text-anchor=\"end\">{}</text>", left - 6, y + 12, bars[i].first)
      << fmt::format("<rect x=\"{}\" y=\"{:.0f}\" width=\"{:.1f}\" height=\"{}\" fill=\"#4a7ab5\"/>", left, y + 2, len, row - 4)
      << fmt::format("<text x=\"{:.1f}\" y=\"{:.0f}\">{:.3g} {}</text>\n", left + len + 4, y + 12, bars[i].second, unit);
  }
  s << "</svg>\n";
  return s.str();
}

std::string histogram_svg(const std::vector<double>& counts, double bin_width, const std::string& title) {
  const int w = 720, h = 260, left = 50, bottom = 30, top = 30;
  double mx = 1;
  for (double c : counts) mx = std::max(mx, c);
  const double bw = static_cast<double>(w - left - 40) / std::max<std::size_t>(1, counts.size());
  std::ostringstream s;
  s << fmt::format("<svg xmlns=\"http://www.w3.org/2000/svg\" width=\"{}\" height=\"{}\" font-family=\"sans-serif\" "
                   "font-size=\"11\">\n<text x=\"4\" y=\"16\" font-size=\"13\">{}</text>\n", w, h, title);
  for (std::size_t i = 0; i < counts.size(); ++i) {
    const double bh = (h - top - bottom) * counts[i] / mx;
    s << fmt::format("<rect x=\"{:.1f}\" y=\"{:.1f}\" width=\"{:.1f}\" height=\"{:.1f}\" fill=\"#c0504d\"/>\n",
                     left + bw * static_cast<double>(i), h - bottom - bh, std::max(0.5, bw - 1), bh);
  }
  for (int t = 0; t <= 4; ++t) {
    const double x = left + (w - left - 40) * t / 4.0;
    s << fmt::format("<text x=\"{:.0f}\" y=\"{}\" text-anchor=\"middle\">{:.1f} cm</text>\n", x, h - 10,
                     100.0 * bin_width * static_cast<double>(counts.size()) * t / 4.0);
  }
  s << "</svg>\n";
  return s.str();
}

}  // namespace

RunSummary read_run(const std::string& label, const std::filesystem::path& path) {
  std::ifstream in(path);
  if (!in) throw Error(path.string() + ": cannot read the run report (run that graph first)");
  RunSummary r{label, path, {}};
  try {
    r.report = nlohmann::json::parse(in);
  } catch (const nlohmann::json::exception& e) {
    throw Error(path.string() + ": not a run report: " + e.what());
  }
  if (!r.report.contains("metrics") || !r.report.contains("nodes"))
    throw Error(path.string() + ": not a cellmap run report (no metrics or nodes)");
  return r;
}

std::string report_markdown(const std::vector<RunSummary>& runs, const ReportNames& n) {
  std::ostringstream md;
  md << "# cellmap: the paper's experiments on a simulated cell\n\n"
     << "Our pipelines run on a session `sim.cell` rendered through a real HoloLens 2 long-throw ray table with "
        "the paper's noise model, measured against the simulation's exact ground truth; the paper's figures are "
        "a real HoloLens against a Faro laser scan of a real laboratory. Distances are restricted to the overlap.\n\n";
  md << "## Map to ground truth (Tables III and IV) [m]\n\n| | ";
  for (const auto& p : kPaper) md << p.name << " | ";
  for (const auto& r : runs) md << "ours: " << r.label << " | ";
  md << "\n|---|";
  for (std::size_t i = 0; i < std::size(kPaper) + runs.size(); ++i) md << "---|";
  md << "\n";
  const std::pair<const char*, std::string> rows[] = {{"mean", "mean"}, {"Hausdorff", "hausdorff"}, {"10th", "p10"},
                                                      {"25th", "p25"}, {"50th", "p50"}, {"75th", "p75"}, {"90th", "p90"}};
  for (std::size_t k = 0; k < std::size(rows); ++k) {
    md << "| " << rows[k].first << " | ";
    for (const auto& p : kPaper) {
      const double v[] = {p.mean, p.hausdorff, p.p10, p.p25, p.p50, p.p75, p.p90};
      md << fmt::format("{:.4f}", v[k]) << " | ";
    }
    for (const auto& r : runs) md << num(r, n.distance + "." + rows[k].second) << " | ";
    md << "\n";
  }
  md << "\nOur Hausdorff distance is bounded by the overlap distance (`max_distance`) the comparison uses; the "
        "paper's includes left-over discrepancies of a changing real room.\n\n";

  // The error beside the uncertainty the registration reported: an error inside 3 sigma is the map's, stated in
  // advance; one outside it would be the silent kind.
  md << "## Referencing the robot\n\n| run | translation error [mm] | rotation error [deg] | reported 3σ [mm] | "
        "reported 3σ [deg] | error within 3σ |\n|---|---|---|---|---|---|\n";
  for (const auto& r : runs) {
    const auto value = [&r](const std::string& key) -> std::optional<double> {
      const auto* v = metric(r, key);
      return v && v->is_number() ? std::optional<double>(v->get<double>()) : std::nullopt;
    };
    const auto et = value(n.referencing + ".translation_mm"), er = value(n.referencing + ".rotation_deg");
    const auto st = value(n.registration + ".sigma_translation"), sr = value(n.registration + ".sigma_rotation_deg");
    const auto fixed = [](const std::optional<double>& v, double scale, const char* f) {
      return v ? fmt::format(fmt::runtime(f), scale * *v) : std::string("–");
    };
    const std::string within = !(et && er && st && sr)              ? "–"
                               : *et <= 3e3 * *st && *er <= 3 * *sr ? "yes"
                                                                    : "**no**";
    md << "| " << r.label << " | " << fixed(et, 1, "{:.1f}") << " | " << fixed(er, 1, "{:.2f}") << " | "
       << fixed(st, 3e3, "{:.0f}") << " | " << fixed(sr, 3, "{:.2f}") << " | " << within << " |\n";
  }
  md << "\nσ is robot.register's own (`sigma_translation`, `sigma_rotation_deg`), which includes the map's stated "
        "error at the robot (`map_error`): a spatial mesh carries the robot with its error field, and no fit against "
        "it can see that.\n";

  md << "\n## Workspace voxels against the cuboid (Table V)\n\n"
     << "| | false positives | false negatives | of which hidden | reachable |\n|---|---|---|---|---|\n"
     << fmt::format("| paper: 12 maps, mean ± sd | {:.2f} ± {:.2f} | {:.2f} ± {:.2f} | | |\n", kPaperFp, kPaperFpSd,
                    kPaperFn, kPaperFnSd);
  for (const auto& r : runs)
    for (const auto& [v, what] : {std::pair{n.voxels, "unpadded"}, std::pair{n.voxels_padded, "1 level of padding"}})
      if (metric(r, v + ".fp"))
        md << "| " << r.label << ", " << what << " | " << num(r, v + ".fp", "{:.0f}") << " | "
           << num(r, v + ".fn", "{:.0f}") << " | " << num(r, v + ".fn_hidden", "{:.0f}") << " | "
           << num(r, v + ".fn_reachable", "{:.0f}") << " |\n";
  if (!n.group.empty()) {
    for (const auto& [v, what] : {std::pair{n.voxels, "unpadded"}, std::pair{n.voxels_padded, "1 level of padding"}}) {
      std::vector<double> fp, fn;
      for (const auto& r : runs)
        if (r.label.rfind(n.group, 0) == 0 && metric(r, v + ".fp")) {
          fp.push_back(metric(r, v + ".fp")->get<double>());
          fn.push_back(metric(r, v + ".fn")->get<double>());
        }
      if (fp.empty()) continue;
      auto stats = [](const std::vector<double>& x) {
        double m = 0, q = 0;
        for (double a : x) m += a;
        m /= static_cast<double>(x.size());
        for (double a : x) q += (a - m) * (a - m);
        return std::pair{m, x.size() > 1 ? std::sqrt(q / static_cast<double>(x.size() - 1)) : 0.0};
      };
      const auto [fpm, fps] = stats(fp);
      const auto [fnm, fns] = stats(fn);
      md << fmt::format("| ours: {} maps '{}*', {}, mean ± sd | {:.2f} ± {:.2f} | {:.2f} ± {:.2f} | | |\n", fp.size(),
                        n.group, what, fpm, fps, fnm, fns);
    }
  }
  md << "\nPadded maps are counted in their finest (half-size) voxels.\n";

  for (const auto& r : runs) {
    md << "\n## " << r.label << "\n\n";
    if (metric(r, n.distance + ".histogram"))
      md << "![distance histogram](histogram_" << slug(r.label) << ".svg)\n\n";
    md << "![per-stage wall time](timings_" << slug(r.label) << ".svg)\n\n"
       << fmt::format("Whole run: {:.2f} s wall, {:.2f} s CPU, {:.0f} MiB peak; graph {} ({}).\n",
                      r.report["total"].value("wall_s", 0.0), r.report["total"].value("cpu_s", 0.0),
                      r.report["total"].value("peak_rss_bytes", 0.0) / 1048576.0,
                      r.report["graph"].value("file", std::string()), r.report["graph"].value("hash", std::string()));
  }
  return md.str();
}

std::map<std::string, std::string> report_svgs(const std::vector<RunSummary>& runs, const ReportNames& n) {
  std::map<std::string, std::string> out;
  for (const auto& r : runs) {
    std::vector<std::pair<std::string, double>> bars;
    for (const auto& node : r.report["nodes"]) bars.emplace_back(node.value("id", std::string()), node.value("wall_s", 0.0));
    out["timings_" + slug(r.label) + ".svg"] = bar_svg(bars, "Per-stage wall time: " + r.label, "s");
    if (const auto* h = metric(r, n.distance + ".histogram"); h && h->is_array()) {
      const auto* bw = metric(r, n.distance + ".histogram_bin_width");
      out["histogram_" + slug(r.label) + ".svg"] =
          histogram_svg(h->get<std::vector<double>>(), bw && bw->is_number() ? bw->get<double>() : 0.002,
                        "Distance to ground truth: " + r.label);
    }
  }
  return out;
}

}  // namespace cellmap::eval
