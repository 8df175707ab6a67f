#include "src/cli/compare_command.h"

#include <tbb/parallel_for.h>
#include <tbb/task_arena.h>

#include <atomic>
#include <chrono>
#include <cmath>
#include <cstdio>
#include <filesystem>
#include <thread>

#include "src/cli/cli_common.h"
#include "src/common/atomic_file.h"
#include "src/common/input_error.h"
#include "src/io/gain_set_json.h"
#include "src/io/run_result_json.h"
#include "src/io/scenario_json.h"
#include "src/io/trace_csv.h"
#include "src/model/mobile_manipulator.h"
#include "src/plot/gnuplot_figures.h"

namespace adrc::cli {

void AddCompareCommand(CLI::App& app, CompareOptions* o) {
  CLI::App* cmd = app.add_subcommand(
      "compare", "Run every controller on the same seeds and compare ITAE per channel");
  cmd->add_option("scenario", o->scenario, "Scenario JSON file")->required();
  cmd->add_option("--seeds", o->seeds, "Number of disturbance seeds per controller")
      ->capture_default_str();
  cmd->add_option("--seed", o->seed, "First seed (default: the scenario's seed)")
      ->check(SeedValidator());
  cmd->add_option("--controllers", o->controllers,
                  "Comma-separated controllers, or 'all' (fuzzy-adrc,adrc,ladrc,ctc-pd)")
      ->capture_default_str();
  cmd->add_option("--gains", o->gains,
                  "Gain-set file for one of the controllers (repeatable); the others keep the "
                  "scenario's gains");
  AddModelOption(cmd, &o->model);
  cmd->add_option("--threads", o->threads, "Worker threads (0 = all cores)")->capture_default_str();
  cmd->add_option("--out", o->out, "Output directory")->capture_default_str();
  cmd->add_flag("--no-figures", o->no_figures, "Do not draw figures");
}

namespace {

struct MeanStd {
  double mean = 0.0, std = 0.0;
};

MeanStd Summarize(const std::vector<double>& x) {
  MeanStd s;
  if (x.empty()) return s;
  for (double v : x) s.mean += v;
  s.mean /= static_cast<double>(x.size());
  if (x.size() > 1) {
    double ss = 0.0;
    for (double v : x) ss += (v - s.mean) * (v - s.mean);
    s.std = std::sqrt(ss / static_cast<double>(x.size() - 1));
  }
  return s;
}

}  // namespace

int RunCompare(const CompareOptions& o) {
  if (o.seeds < 1 || o.seeds > 100000) {
    throw InputError("--seeds = " + std::to_string(o.seeds) + ": must be in [1, 100000]");
  }
  if (o.threads < 0)
    throw InputError("--threads = " + std::to_string(o.threads) + ": must be >= 1 (or 0 = all)");
  Scenario base = LoadScenarioForRun(o.scenario, std::nullopt);
  if (o.model) ApplyModelFile(*o.model, &base);
  const std::vector<ControllerKind> kinds = ParseControllerList(o.controllers);
  std::vector<std::optional<GainSet>> gain_sets(kinds.size());
  for (const std::string& file : o.gains) {
    GainSet g = LoadGainSetFile(file);
    bool used = false;
    for (std::size_t c = 0; c < kinds.size(); ++c) {
      if (kinds[c] != g.controller.kind) continue;
      if (gain_sets[c])
        throw InputError("--gains " + file + ": a second gain set for " +
                         std::string(ControllerName(kinds[c])));
      Scenario check = base;
      ApplyGainSet(g, kinds[c], &check);  // validates against this scenario
      gain_sets[c] = std::move(g);
      used = true;
    }
    if (!used) {
      throw InputError("--gains " + file + ": gain set for " +
                       std::string(ControllerName(g.controller.kind)) +
                       ", which is not among --controllers " + o.controllers);
    }
  }
  const std::uint64_t first_seed = o.seed.value_or(base.seed);
  const std::filesystem::path out(o.out);
  const std::filesystem::path data_dir = out / "figure-data";

  const int n_ctrl = static_cast<int>(kinds.size());
  const int n = n_ctrl * o.seeds;
  std::vector<RunResult> results(static_cast<std::size_t>(n));  // one preallocated slot per run
  std::atomic<int> done{0};
  const auto t0 = std::chrono::steady_clock::now();
  const int threads =
      o.threads > 0 ? o.threads : static_cast<int>(std::thread::hardware_concurrency());
  tbb::task_arena arena(std::max(1, threads));
  arena.execute([&] {
    tbb::parallel_for(0, n, [&](int idx) {
      const int c = idx / o.seeds, k = idx % o.seeds;
      Scenario s = base;
      s.controller.kind = kinds[static_cast<std::size_t>(c)];
      if (const auto& g = gain_sets[static_cast<std::size_t>(c)]) s.controller = g->controller;
      auto controller = MakeController(s.controller, s.nominal);
      const std::uint64_t seed = ComparisonSeed(first_seed, k);
      if (k == 0) {
        // The first seed's path and errors, every 20th control step, for the figures.
        AtomicFileWriter file(data_dir / (std::string(ControllerName(s.controller.kind)) + ".csv"));
        FigureDataWriter writer(file.stream());
        DecimatedTrace decimated(&writer, 20);
        results[static_cast<std::size_t>(idx)] = RunClosedLoop(s, *controller, seed, &decimated);
        file.Commit();
      } else {
        results[static_cast<std::size_t>(idx)] = RunClosedLoop(s, *controller, seed);
      }
      done.fetch_add(1);
    });
  });
  const double wall = std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();

  // Summaries: ITAE per channel and summed, over the seeds.
  nlohmann::json jc = nlohmann::json::array();
  std::vector<std::array<MeanStd, 5>> itae(static_cast<std::size_t>(n_ctrl));
  std::vector<int> diverged(static_cast<std::size_t>(n_ctrl), 0);
  for (int c = 0; c < n_ctrl; ++c) {
    nlohmann::json runs = nlohmann::json::array();
    std::array<std::vector<double>, 5> values;
    for (int k = 0; k < o.seeds; ++k) {
      const RunResult& r = results[static_cast<std::size_t>(c * o.seeds + k)];
      runs.push_back(RunResultToJson(r));
      if (r.status != RunStatus::kCompleted) ++diverged[static_cast<std::size_t>(c)];
      for (int ch = 0; ch < 4; ++ch) {
        values[static_cast<std::size_t>(ch)].push_back(
            r.metrics.channel[static_cast<std::size_t>(ch)].itae);
      }
      values[4].push_back(r.metrics.sum.itae);
    }
    nlohmann::json summary = nlohmann::json::object();
    for (int ch = 0; ch < 5; ++ch) {
      const MeanStd s = Summarize(values[static_cast<std::size_t>(ch)]);
      itae[static_cast<std::size_t>(c)][static_cast<std::size_t>(ch)] = s;
      summary[ch < 4 ? kChannelNames[ch] : "sum"] = {{"mean", s.mean}, {"std", s.std}};
    }
    const auto& g = gain_sets[static_cast<std::size_t>(c)];
    jc.push_back({{"controller", ControllerName(kinds[static_cast<std::size_t>(c)])},
                  {"gains_file", g ? nlohmann::json(g->source) : nlohmann::json("scenario")},
                  {"diverged_runs", diverged[static_cast<std::size_t>(c)]},
                  {"itae", summary},
                  {"runs", runs}});
  }
  nlohmann::json winners = nlohmann::json::object();
  std::array<int, 5> best{};
  for (int ch = 0; ch < 5; ++ch) {
    int b = 0;
    for (int c = 1; c < n_ctrl; ++c) {
      if (itae[static_cast<std::size_t>(c)][static_cast<std::size_t>(ch)].mean <
          itae[static_cast<std::size_t>(b)][static_cast<std::size_t>(ch)].mean)
        b = c;
    }
    best[static_cast<std::size_t>(ch)] = b;
    winners[ch < 4 ? kChannelNames[ch] : "sum"] =
        ControllerName(kinds[static_cast<std::size_t>(b)]);
  }
  std::vector<std::uint64_t> seeds;
  for (int k = 0; k < o.seeds; ++k) seeds.push_back(ComparisonSeed(first_seed, k));
  nlohmann::json j = {{"schema", "adrc.compare/1"},
                      {"program", ProgramInfoJson()},
                      {"scenario_file", o.scenario},
                      {"model_file", o.model ? nlohmann::json(*o.model) : nlohmann::json(nullptr)},
                      {"scenario_hash", ScenarioHash(base)},
                      {"seeds", seeds},
                      {"metric", "ITAE [m·s²] per channel, mean and sample std over the seeds"},
                      {"lowest_mean_itae", winners},
                      {"controllers", jc}};
  j["scenario"] = ScenarioToJson(base);
  WriteFileAtomically(out / "compare.json", DumpJson(j));

  std::printf("%s: %d controllers x %d seeds (%llu..%llu), %.2f s wall on %d threads\n",
              base.name.c_str(), n_ctrl, o.seeds, static_cast<unsigned long long>(first_seed),
              static_cast<unsigned long long>(seeds.back()), wall, threads);
  std::printf("ITAE [m·s²], mean ± std over seeds (* = lowest mean)\n");
  std::printf("%-11s", "controller");
  for (int ch = 0; ch < 5; ++ch) std::printf(" %21s", ch < 4 ? kChannelNames[ch] : "sum");
  std::printf("  diverged\n");
  for (int c = 0; c < n_ctrl; ++c) {
    std::printf("%-11s", std::string(ControllerName(kinds[static_cast<std::size_t>(c)])).c_str());
    for (int ch = 0; ch < 5; ++ch) {
      const MeanStd& s = itae[static_cast<std::size_t>(c)][static_cast<std::size_t>(ch)];
      char cell[64];
      std::snprintf(cell, sizeof(cell), "%.4g ± %.2g%s", s.mean, s.std,
                    best[static_cast<std::size_t>(ch)] == c ? " *" : "  ");
      std::printf(" %21s", cell);
    }
    std::printf("  %d/%d\n", diverged[static_cast<std::size_t>(c)], o.seeds);
  }
  std::printf("wrote %s\n", (out / "compare.json").c_str());

  if (!o.no_figures) {
    const std::filesystem::path fig = out / "figures";
    std::filesystem::create_directories(fig);
    auto data = [&](ControllerKind k) {
      return (data_dir / (std::string(ControllerName(k)) + ".csv")).string();
    };
    const ControllerKind main_kind = kinds.front();
    const FigureFiles f2 = PlotPlanarPaths(
        data(main_kind), (fig / "fig2-paths").string(),
        std::string(ControllerName(main_kind)) + " on " + base.name + ": desired and actual paths");
    std::vector<FigureSeries> series;
    for (ControllerKind k : kinds) {
      if (k == ControllerKind::kFuzzyAdrc || k == ControllerKind::kAdrc) {
        series.push_back({std::string(ControllerName(k)), data(k)});
      }
    }
    if (series.empty()) series.push_back({std::string(ControllerName(main_kind)), data(main_kind)});
    const FigureFiles f3 = PlotErrorComparison(
        series, "e_xa", "x error of the end effector [mm]", (fig / "fig3-error-x").string(),
        "End-effector x error, seed " + std::to_string(first_seed) + " (" + base.name + ")");
    const FigureFiles f4 = PlotErrorComparison(
        series, "e_ya", "y error of the end effector [mm]", (fig / "fig4-error-y").string(),
        "End-effector y error, seed " + std::to_string(first_seed) + " (" + base.name + ")");
    std::printf("figures: %s, %s, %s (and .svg)\n", f2.png.c_str(), f3.png.c_str(), f4.png.c_str());
  }
  int total_diverged = 0;
  for (int d : diverged) total_diverged += d;
  return total_diverged == 0 ? 0 : 3;
}

}  // namespace adrc::cli
