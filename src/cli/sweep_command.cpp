// `andi sweep`: parameter studies and Monte Carlo runs of the F-15 closed loop on every core,
// sharded across machines (dsn~sweep-runs~1), and the parameters by name (dsn~sweep-parameters~1).
#include <chrono>
#include <filesystem>
#include <optional>
#include <cstdlib>
#include <iostream>
#include <memory>
#include <thread>
#include <unistd.h>

#include <CLI/CLI.hpp>

#include "andi/core/text_file.hpp"
#include "andi/sim/parameters.hpp"
#include "andi/sim/scenarios.hpp"
#include "andi/sim/sweep.hpp"
#include "cli/commands.hpp"
#include "cli/gnuplot.hpp"

namespace andi::cli {
namespace {

struct SweepArgs {
  bool list_parameters = false;
  std::string file, out, shard;
  int threads = 0;
  std::vector<std::string> shards;
  std::string x, y, metric;
  std::vector<std::string> where;
};

// [impl->dsn~sweep-runs~1]
int sweep_plot(const SweepArgs& a) {
  std::vector<std::pair<std::string, double>> where;
  for (const std::string& w : a.where) where.push_back(sim::parse_parameter_assignment(w));
  const std::string script_text = sim::sweep_heat_map_script(read_text_file(a.file), a.file, a.x, a.y, a.metric, where);
  const std::optional<std::filesystem::path> gnuplot = gnuplot_or_explain("andi sweep plot");
  if (!gnuplot) return kExitUsage;
  const std::filesystem::path png = std::filesystem::absolute(a.out), script = png.string() + ".gp";
  write_text_file_atomically(script, script_text);
  const std::filesystem::path partial = png.string() + ".partial.png";
  const int status = run_gnuplot(*gnuplot, script, partial);
  if (status != 0)
    throw Error("gnuplot failed on " + script.string() + " (exit status " + std::to_string(status) + ")");
  std::filesystem::rename(partial, png);
  std::cout << "wrote " << png.string() << " (gnuplot script " << script.string() << ")\n";
  return kExitOk;
}

// The shard: --shard, else a Slurm array task's (SLURM_ARRAY_TASK_ID of SLURM_ARRAY_TASK_COUNT), else 0/1.
std::pair<int, int> shard_of(const SweepArgs& a) {
  if (!a.shard.empty()) return sim::parse_shard(a.shard);
  const char* id = std::getenv("SLURM_ARRAY_TASK_ID");
  const char* count = std::getenv("SLURM_ARRAY_TASK_COUNT");
  if (id && count) return sim::parse_shard(std::string(id) + "/" + count);
  return {0, 1};
}

// [impl->dsn~sweep-runs~1]
int sweep_run(const SweepArgs& a) {
  const sim::SweepSpec spec = sim::parse_sweep(read_text_file(a.file), a.file);
  sim::SweepRunOptions o;
  std::tie(o.shard, o.shard_count) = shard_of(a);
  o.threads = a.threads > 0 ? a.threads : std::max(1, static_cast<int>(std::thread::hardware_concurrency()));
  o.out_prefix = a.out;
  if (o.shard_count > 1) o.out_prefix += ".shard-" + std::to_string(o.shard);
  const auto start = std::chrono::steady_clock::now();
  if (isatty(STDERR_FILENO)) {
    o.on_progress = [start](long long done, long long total) {
      const double elapsed = std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
      std::cerr << "\r  " << done << " / " << total << " cases, "
                << static_cast<long long>(elapsed / done * (total - done)) << " s left   " << std::flush;
      if (done == total) std::cerr << "\n";
    };
  }
  const sim::SweepRunSummary s = sim::run_sweep(spec, o);
  const double wall = std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
  std::cout << "sweep " << a.file << " (" << spec.scenario << "): " << s.total << " cases, shard " << o.shard << "/"
            << o.shard_count << ": " << s.run << " run, " << s.skipped << " already written, " << s.failed
            << " with an error, " << wall << " s wall on " << o.threads << " threads\n"
            << "out: " << o.out_prefix << ".csv, " << o.out_prefix << ".jsonl (CPU time per case: " << o.out_prefix
            << ".cpu.csv)\n";
  return kExitOk;
}

}  // namespace

// [impl->req~cli-sweep~1]
void add_sweep_command(CLI::App& app, int& exit_code) {
  auto args = std::make_shared<SweepArgs>();
  CLI::App* sub = app.add_subcommand(
      "sweep",
      "Parameter studies and Monte Carlo runs of the F-15 closed loop (dsn~sweep-runs~1).\n"
      "  andi sweep run FILE --out PREFIX [--threads N] [--shard K/N]\n"
      "  andi sweep merge --out PREFIX SHARD_PREFIX...\n"
      "  andi sweep plot PREFIX.csv --x NAME --y NAME --metric NAME [--where NAME=VALUE]... --out FILE.png\n"
      "  andi sweep --list-parameters");
  sub->add_flag("--list-parameters", args->list_parameters,
                "List every parameter by name with its unit, default (sim1) and valid range");
  sub->callback([args, sub, &exit_code] {
    if (!sub->get_subcommands().empty()) return;
    if (!args->list_parameters) throw CLI::CallForHelp();
    std::cout << sim::format_run_parameters(std::get<sim::F15RunOptions>(sim::scenario("sim1").options));
    exit_code = kExitOk;
  });
  CLI::App* run = sub->add_subcommand("run", "Run the cases of a sweep file (JSON) in parallel; resumable");
  run->add_option("file", args->file, "The sweep file")->required()->check(CLI::ExistingFile);
  run->add_option("--out", args->out, "Output prefix: PREFIX.csv, PREFIX.jsonl, PREFIX.cpu.csv")->required();
  run->add_option("--threads", args->threads, "Worker threads (default: every core)")->check(CLI::Range(1, 256));
  run->add_option("--shard", args->shard,
                  "Run every N-th case from K, as K/N (default: SLURM_ARRAY_TASK_ID/SLURM_ARRAY_TASK_COUNT when set, "
                  "else 0/1); the outputs get .shard-K before their suffix");
  run->callback([args, &exit_code] { exit_code = sweep_run(*args); });
  CLI::App* merge = sub->add_subcommand("merge", "Merge the shards' outputs into the bytes of an unsharded run");
  merge->add_option("shards", args->shards, "The shards' output prefixes (PREFIX.shard-K)")->required();
  merge->add_option("--out", args->out, "Output prefix")->required();
  CLI::App* plot = sub->add_subcommand("plot", "Heat map of a metric over two parameters, departures marked (gnuplot)");
  plot->add_option("file", args->file, "A sweep's PREFIX.csv")->required()->check(CLI::ExistingFile);
  plot->add_option("--x", args->x, "Parameter on the x axis")->required();
  plot->add_option("--y", args->y, "Parameter on the y axis")->required();
  plot->add_option("--metric", args->metric, "Metric for the colour, e.g. max_abs_beta_deg")->required();
  plot->add_option("--where", args->where, "Fix another parameter, NAME=VALUE (repeatable)")
      ->type_size(1)
      ->allow_extra_args(false)
      ->take_all();
  plot->add_option("--out", args->out, "The PNG to write (its gnuplot script beside it, FILE.png.gp)")->required();
  plot->callback([args, &exit_code] { exit_code = sweep_plot(*args); });
  merge->callback([args, &exit_code] {
    sim::merge_sweep(args->shards, args->out);
    std::cout << "merged " << args->shards.size() << " shards into " << args->out << ".csv, " << args->out
              << ".jsonl\n";
    exit_code = kExitOk;
  });
}

}  // namespace andi::cli
