// `andi conform DIR [--results DIR2]`: runs every vector file DIR/*.json against the library, or
// against another implementation's outputs DIR2/<item>.json. Exit 0 all within tolerance, 1 a
// vector outside (or a field missing, unexpected, of another shape), 2 unusable input.
#include <algorithm>
#include <filesystem>
#include <iostream>
#include <memory>
#include <CLI/CLI.hpp>

#include "andi/core/text_file.hpp"
#include "andi/oracle/conformance.hpp"
#include "cli/commands.hpp"

namespace andi::cli {
namespace {

namespace fs = std::filesystem;

struct ConformArgs {
  std::string dir;
  std::string results;
};

nlohmann::json read_json_file(const fs::path& path) {
  return oracle::parse_json_text(read_text_file(path), path.string());
}

// [impl->req~cli-conform~1]
int run_conform(const ConformArgs& args) {
  if (!fs::is_directory(args.dir)) throw oracle::EvalInputError("conform: " + args.dir + " is not a folder");
  std::vector<fs::path> files;
  for (const auto& entry : fs::directory_iterator(args.dir)) {
    if (entry.is_regular_file() && entry.path().extension() == ".json") files.push_back(entry.path());
  }
  std::sort(files.begin(), files.end());
  if (files.empty()) throw oracle::EvalInputError("conform: no vector files (*.json) in " + args.dir);
  std::vector<oracle::ItemConformance> items;
  for (const auto& file : files) {
    const nlohmann::json vectors = read_json_file(file);
    if (args.results.empty()) {
      items.push_back(oracle::conform_vector_file(vectors, file.string()));
    } else {
      const nlohmann::json results = read_json_file(fs::path(args.results) / file.filename());
      items.push_back(oracle::conform_vector_file(vectors, file.string(), &results));
    }
  }
  std::cout << oracle::format_conformance(items);
  const bool ok = std::all_of(items.begin(), items.end(), [](const oracle::ItemConformance& i) { return i.ok(); });
  return ok ? kExitOk : kExitFindings;
}

}  // namespace

void add_conform_command(CLI::App& app, int& exit_code) {
  auto args = std::make_shared<ConformArgs>();
  CLI::App* sub = app.add_subcommand(
      "conform", "Run conformance vectors (DIR/<item>.json) against the library, or against another\n"
                 "implementation's outputs (--results). Exit 0 all within tolerance, 1 outside, 2 unusable input.");
  sub->add_option("dir", args->dir, "Folder of vector files (golden/vectors)")->required();
  sub->add_option("--results", args->results,
                  "Folder of another implementation's outputs: <item>.json with {\"vectors\": [{\"name\", \"output\"}]}");
  sub->callback([args, &exit_code] { exit_code = run_conform(*args); });
}

}  // namespace andi::cli
