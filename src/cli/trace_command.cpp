// `andi trace`: checks spec items against coverage tags and writes the matrix.
#include <filesystem>
#include <iostream>
#include <memory>
#include <CLI/CLI.hpp>

#include "andi/core/error.hpp"
#include "andi/core/text_file.hpp"
#include "andi/trace/checker.hpp"
#include "andi/trace/report.hpp"
#include "cli/commands.hpp"
#include "cli/renamed_options.hpp"

namespace andi::cli {
namespace {

struct TraceArgs {
  std::string root = ".";
  std::string out;
  std::string index;
  bool no_index = false;
};

// [impl->req~cli-trace~1]
int run_trace(const TraceArgs& args) {
  namespace fs = std::filesystem;
  trace::TraceOptions options = trace::default_trace_options(fs::path(args.root));
  if (args.no_index) {
    options.index.reset();
  } else if (!args.index.empty()) {
    options.index = fs::path(args.index);
  }
  const trace::TraceReport report = trace::trace_tree(options);

  const fs::path out = args.out.empty() ? options.root / "build" / "trace" : fs::path(args.out);
  write_text_file_atomically(out / "trace-matrix.md", trace::matrix_markdown(report));
  write_text_file_atomically(out / "trace-matrix.json", trace::matrix_json(report).dump(2) + "\n");

  std::cerr << trace::defect_lines(report);
  std::cout << "andi trace: " << trace::summary_line(report) << "\n"
            << "reference index: " << (options.index ? options.index->generic_string() : std::string("none"))
            << "\nmatrix: " << (out / "trace-matrix.md").generic_string() << ", "
            << (out / "trace-matrix.json").generic_string() << "\n";
  return report.ok() ? kExitOk : kExitFindings;
}

}  // namespace

void add_trace_command(CLI::App& app, int& exit_code) {
  auto args = std::make_shared<TraceArgs>();
  CLI::App* sub = app.add_subcommand(
      "trace",
      "Check every spec item against the coverage tags in src/, tests/, proofs_checks/ and golden/;\n"
      "write the traceability matrix (Markdown and JSON). Exit 1 on any defect: duplicate IDs,\n"
      "malformed or dangling tags, unmet Needs of non-draft items, index IDs without an item.");
  sub->add_option("--root", args->root, "Repository top holding spec/ (default: .)");
  add_renamed_option(*sub, "--out-dir", "--out", args->out,
                     "Folder for trace-matrix.md and trace-matrix.json (default: ROOT/build/trace)");
  sub->add_option("--index", args->index,
                  std::string("Reference list of IDs that must all be items (default: ROOT/") +
                      trace::kDefaultIndexPath + " if present)");
  sub->add_flag("--no-index", args->no_index, "Do not compare with a reference index");
  sub->callback([args, &exit_code] { exit_code = run_trace(*args); });
}

}  // namespace andi::cli
