// `andi conform DIR [--results DIR2] [--fields a,b]`: runs every vector file DIR/*.json against
// the library, or against another implementation's outputs DIR2/<item>.json. Exit 0 all within
// tolerance, 1 a vector outside (or a field missing, unexpected, of another shape, a results file
// missing, malformed or ambiguous), 2 unusable input.
#include <algorithm>
#include <filesystem>
#include <iostream>
#include <memory>
#include <CLI/CLI.hpp>

#include "andi/core/json_text.hpp"
#include "andi/core/text_file.hpp"
#include "andi/oracle/conformance.hpp"
#include "cli/commands.hpp"

namespace andi::cli {
namespace {

namespace fs = std::filesystem;

struct ConformArgs {
  std::string dir;
  std::string results;
  std::vector<std::string> fields;
};

nlohmann::json read_json_file(const fs::path& path) {
  return oracle::parse_json_text(read_text_file(path), path.string());
}

// The verdict on one vector file against another implementation's results file: a results file
// that is missing, not a file, unreadable or malformed is that item's finding, and the run goes on.
oracle::ItemConformance conform_against(const nlohmann::json& vectors, const fs::path& file,
                                        const fs::path& results_path, const std::vector<std::string>& fields) {
  std::error_code ec;
  if (!fs::exists(results_path, ec)) {
    return oracle::conform_without_results(vectors, file.string(), "no results file '" + results_path.string() + "'");
  }
  if (!fs::is_regular_file(results_path, ec)) {
    return oracle::conform_without_results(vectors, file.string(),
                                           "the results file '" + results_path.string() + "' is not a file");
  }
  nlohmann::json results;
  try {
    // Python's json.dump writes NaN and Infinity: read, and failed in their vectors.
    results = parse_json_allowing_non_finite(read_text_file(results_path), results_path.string());
  } catch (const Error& e) {
    return oracle::conform_without_results(vectors, file.string(), e.what());
  }
  oracle::ItemConformance item = oracle::conform_vector_file(vectors, file.string(), &results, fields);
  return item;
}

// [impl->req~cli-conform~1]
int run_conform(const ConformArgs& args) {
  const std::vector<fs::path> files = oracle::vector_files_in(args.dir);
  if (!args.results.empty() && !fs::is_directory(args.results)) {
    throw oracle::EvalInputError("conform: --results " + args.results + " is not a folder");
  }
  std::vector<oracle::ItemConformance> items;
  for (const auto& file : files) {
    const nlohmann::json vectors = read_json_file(file);
    if (args.results.empty()) {
      items.push_back(oracle::conform_vector_file(vectors, file.string(), nullptr, args.fields));
    } else {
      items.push_back(conform_against(vectors, file, fs::path(args.results) / file.filename(), args.fields));
    }
  }
  std::cout << oracle::format_conformance(items);
  const bool ok = std::all_of(items.begin(), items.end(), [](const oracle::ItemConformance& i) { return i.ok(); });
  return ok ? kExitOk : kExitFindings;
}

}  // namespace

void add_conform_command(CLI::App& app, int& exit_code) {
  auto args = std::make_shared<ConformArgs>();
  CLI::App* sub =
      app.add_subcommand("conform",
                         "Run conformance vectors (DIR/<item>.json) against the library, or against another\n"
                         "implementation's outputs (--results). Exit 0 all within tolerance, 1 outside (or a results\n"
                         "file missing, malformed, of another item, with a name twice or a name not in the vectors),\n"
                         "2 unusable input.");
  sub->add_option("dir", args->dir, "Folder of vector files (golden/vectors)")->required();
  sub->add_option("--results", args->results,
                  "Folder of another implementation's outputs, one file per vector file of the same name:\n"
                  "<item>.json = {\"item\": \"<item>\", \"vectors\": [{\"name\": ..., \"output\": {...}}]},\n"
                  "each name once, from the vector file; NaN, Infinity, -Infinity (as Python's json.dump\n"
                  "writes them) fail their vector");
  sub->add_option("--fields", args->fields, "Compare only these output fields (a,b), the others not at all")
      ->delimiter(',');
  sub->callback([args, &exit_code] { exit_code = run_conform(*args); });
}

}  // namespace andi::cli
