// `andi eval`: any registered spec item evaluated from JSON (the oracle of spec/oracle.md).
//   andi eval --list                          the items with their titles
//   andi eval <item> --schema                 inputs and outputs with shapes, units and ranges (JSON)
//   andi eval <item> [--input FILE|-]         JSON object in (stdin by default), JSON object out
//   andi eval <item> --make-vectors [--out F | --out-dir DIR]  the conformance vectors of the item
//   andi eval --make-vectors --out-dir DIR    every item's vectors, DIR/<item>.json
#include <filesystem>
#include <iostream>
#include <iterator>
#include <memory>
#include <CLI/CLI.hpp>

#include "andi/core/text_file.hpp"
#include "andi/oracle/conformance.hpp"
#include "andi/oracle/eval_registry.hpp"
#include "cli/commands.hpp"

#ifndef ANDI_VERSION
#error "ANDI_VERSION must be defined by the build"
#endif

namespace andi::cli {
namespace {

struct EvalArgs {
  std::string item;
  std::string input = "-";
  std::string out;
  std::string out_dir;
  bool list = false;
  bool schema = false;
  bool make_vectors = false;
};

std::string read_input(const std::string& path) {
  if (path == "-") return {std::istreambuf_iterator<char>(std::cin), std::istreambuf_iterator<char>()};
  return read_text_file(path);
}

std::string vector_file_text(const oracle::EvalItem& item) {
  const std::string by = "andi eval " + item.id + " --make-vectors (andi " + ANDI_VERSION + ")";
  return oracle::make_vector_file(item, by).dump(1) + "\n";
}

// [impl->req~cli-eval~1]
int run_eval(const EvalArgs& args) {
  if (args.list) {
    for (const auto& item : oracle::eval_items()) std::cout << item.id << "\t" << item.title << "\n";
    return kExitOk;
  }
  if (args.make_vectors && args.item.empty()) {
    if (args.out_dir.empty()) throw oracle::EvalInputError("eval --make-vectors without an item needs --out-dir");
    for (const auto& item : oracle::eval_items()) {
      const auto path = std::filesystem::path(args.out_dir) / (item.id + ".json");
      write_text_file_atomically(path, vector_file_text(item));
      std::cout << "wrote " << path.string() << "\n";
    }
    return kExitOk;
  }
  if (args.item.empty()) throw oracle::EvalInputError("eval: name an item (andi eval --list shows them)");
  if (!args.make_vectors && (!args.out.empty() || !args.out_dir.empty())) {
    throw oracle::EvalInputError(std::string("eval ") + args.item + ": " + (args.out.empty() ? "--out-dir" : "--out") +
                                 " applies to --make-vectors only");
  }
  if (!args.out.empty() && !args.out_dir.empty()) {
    throw oracle::EvalInputError("eval " + args.item + " --make-vectors: give --out FILE or --out-dir DIR, not both");
  }
  const oracle::EvalItem& item = oracle::find_item(args.item);
  if (args.schema) {
    std::cout << oracle::item_schema(item).dump(2) << "\n";
  } else if (args.make_vectors) {
    const std::string text = vector_file_text(item);
    if (!args.out_dir.empty()) {  // DIR/<item>.json, as without an item (issue 20: ignored)
      const auto path = std::filesystem::path(args.out_dir) / (item.id + ".json");
      write_text_file_atomically(path, text);
      std::cout << "wrote " << path.string() << "\n";
    } else if (args.out.empty()) {
      std::cout << text;
    } else {
      write_text_file_atomically(args.out, text);
    }
  } else {
    std::cout << oracle::evaluate_json(item.id, read_input(args.input));
  }
  return kExitOk;
}

}  // namespace

void add_eval_command(CLI::App& app, int& exit_code) {
  auto args = std::make_shared<EvalArgs>();
  CLI::App* sub = app.add_subcommand(
      "eval",
      "Evaluate a spec item from JSON: a JSON object of the inputs in (--input, stdin by default), a\n"
      "JSON object of the outputs out; SI units, vectors as arrays, matrices as arrays of rows.\n"
      "Exit 2 for input that does not fit (the message names the item, the field and the value).");
  sub->add_option("item", args->item, "Spec ID of the item (andi eval --list)");
  sub->add_option("--input", args->input, "JSON file of the inputs, - for stdin (default)");
  sub->add_flag("--list", args->list, "List the items");
  sub->add_flag("--schema", args->schema, "Print the item's inputs and outputs with shapes, units and ranges");
  sub->add_flag("--make-vectors", args->make_vectors, "Generate the item's conformance vectors (seeded)");
  sub->add_option("--out", args->out, "With --make-vectors: write the vectors to this file (atomically)");
  sub->add_option("--out-dir", args->out_dir,
                  "With --make-vectors: write DIR/<item>.json, for the item given or for every item");
  sub->callback([args, &exit_code] { exit_code = run_eval(*args); });
}

}  // namespace andi::cli
