#pragma once
// Parameter studies and Monte Carlo runs of the F-15 closed loop (dsn~sweep-runs~1): a sweep
// file names a scenario (or "claims", the six runs of `andi claims`), parameters by their names
// of dsn~sweep-parameters~1 with grid values or seeded distributions, and the cases are the grid's
// product (times `samples` draws when a distribution is given). Cases run on a thread pool; each
// case's draws depend only on the sweep's seed and the case's index, and rows are written in
// index order, so the output is byte-identical whatever the thread count and the sharding.
#include <cstdint>
#include <functional>
#include <string>
#include <utility>
#include <vector>

namespace andi::sim {

struct SweepParameter {
  enum class Kind { grid, uniform, normal };
  std::string name;
  Kind kind = Kind::grid;
  std::vector<double> values;  // grid
  double a = 0.0, b = 0.0;     // uniform [a, b); normal mean a, standard deviation b
};

struct SweepSpec {
  std::string scenario;                    // a name of `andi run`'s F-15 scenarios, or "claims"
  std::vector<SweepParameter> parameters;  // in file order; the last grid parameter varies fastest
  long long samples = 1;                   // draws per grid point when a distribution is given
  std::uint64_t seed = 1;                  // of the distributions' draws
};

// Reads a sweep file (JSON, dsn~sweep-runs~1); throws andi::Error naming the file, the key and
// the reason (unknown parameter or scenario, a value outside its range, an empty grid, ...).
SweepSpec parse_sweep(const std::string& json_text, const std::string& source_name);

// The number of cases, and the parameter values of case `index` (in the order of spec.parameters).
long long sweep_case_count(const SweepSpec& spec);
std::vector<double> sweep_case_values(const SweepSpec& spec, long long index);

// The metric names of a sweep of that scenario, in the column order of the output.
std::vector<std::string> sweep_metric_names(const std::string& scenario);

struct SweepCaseResult {
  long long index = 0;
  std::vector<double> values;   // the parameters
  std::vector<double> metrics;  // sweep_metric_names order; NaN where the run gave none
  std::string status = "ok";    // "ok", or "error" (andi::Error, a non-finite signal, ...)
  std::string error;
  double cpu_s = 0.0;  // thread CPU time of the case (not part of the byte-identical outputs)
};

// Flies one case.
SweepCaseResult run_sweep_case(const SweepSpec& spec, long long index);

// The CSV header and one row; the JSON Lines record of one row (shortest round-trip numbers).
std::string sweep_csv_header(const SweepSpec& spec);
std::string sweep_csv_row(const SweepSpec& spec, const SweepCaseResult& result);
std::string sweep_json_line(const SweepSpec& spec, const SweepCaseResult& result);

struct SweepRunOptions {
  int threads = 1;
  int shard = 0, shard_count = 1;  // run the cases with index % shard_count == shard
  std::string out_prefix;          // writes <prefix>.csv, <prefix>.jsonl and <prefix>.cpu.csv
  std::function<void(long long done, long long total)> on_progress;
};

struct SweepRunSummary {
  long long total = 0, skipped = 0, run = 0, failed = 0;
};

// Runs the shard's cases not yet in <prefix>.csv (resumable: a rerun appends the rest; a partial
// last line is dropped), writing each row as soon as every row before it is done.
SweepRunSummary run_sweep(const SweepSpec& spec, const SweepRunOptions& options);

// Merges the shards' outputs (<prefix>.csv and .jsonl each) into exactly the bytes of an
// unsharded run: same header, every case once, in index order. Throws andi::Error for a header
// mismatch, a case given twice or a case missing.
void merge_sweep(const std::vector<std::string>& shard_prefixes, const std::string& out_prefix);

// The gnuplot script of a heat map of `metric` over two parameters of a sweep's CSV output, the
// other parameters fixed by `where` (name, value); departed cases are marked "D", failed cases
// "E". The PNG goes to the gnuplot variable `png`. Throws andi::Error naming the column or the
// cell when a name is unknown or several rows fall on one cell (dsn~sweep-runs~1).
std::string sweep_heat_map_script(const std::string& csv_text, const std::string& source, const std::string& x,
                                  const std::string& y, const std::string& metric,
                                  const std::vector<std::pair<std::string, double>>& where);

// "K/N" with 0 <= K < N; throws andi::Error otherwise.
std::pair<int, int> parse_shard(const std::string& text);

}  // namespace andi::sim
