// `andi list`: every spec item with its status and where it is written.
#include <filesystem>
#include <iomanip>
#include <iostream>
#include <memory>

#include <nlohmann/json.hpp>
#include <CLI/CLI.hpp>

#include "andi/core/error.hpp"
#include "andi/trace/spec_parser.hpp"
#include "cli/commands.hpp"

namespace andi::cli {
namespace {

struct ListArgs {
  std::string root = ".";
  std::string status = "all";
  bool json = false;
};

// [impl->req~cli-list~1]
int run_list(const ListArgs& args) {
  namespace fs = std::filesystem;
  const fs::path spec_dir = fs::path(args.root) / "spec";
  if (!fs::is_directory(spec_dir)) {
    throw Error("no spec/ folder in '" + args.root + "': run from the repository top or pass --root");
  }
  const auto spec = trace::parse_spec_tree(args.root, spec_dir);
  nlohmann::json rows = nlohmann::json::array();
  for (const auto& item : spec.items) {
    const std::string status = item.draft ? "draft" : "approved";
    if (args.status != "all" && args.status != status) continue;
    if (args.json) {
      rows.push_back({{"id", item.id.str()},
                      {"status", status},
                      {"title", item.title},
                      {"file", item.where.file},
                      {"line", item.where.line}});
    } else {
      std::cout << std::left << std::setw(40) << item.id.str() << " " << std::setw(8) << status << " " << std::setw(34)
                << item.where.str() << " " << item.title << "\n";
    }
  }
  if (args.json) std::cout << rows.dump(2) << "\n";
  for (const auto& d : spec.defects) std::cerr << d.where.str() << ": " << d.message << "\n";
  return spec.defects.empty() ? kExitOk : kExitFindings;
}

}  // namespace

void add_list_command(CLI::App& app, int& exit_code) {
  auto args = std::make_shared<ListArgs>();
  CLI::App* sub = app.add_subcommand("list", "List every spec item: ID, status (draft or approved), file:line, title.");
  sub->add_option("--root", args->root, "Repository top holding spec/ (default: .)");
  sub->add_option("--status", args->status, "Show only items of this status")
      ->check(CLI::IsMember({"all", "draft", "approved"}));
  sub->add_flag("--json", args->json, "Write JSON instead of aligned text");
  sub->callback([args, &exit_code] { exit_code = run_list(*args); });
}

}  // namespace andi::cli
