// `andi report --out-dir DIR [--root DIR] [--figures]`: the reviewer's dossier (req~andi-report~1).
// DIR/index.html, self-contained, links every piece written beside it: the trace matrix, the
// claims table, the benchmark's Theorem 1 report, the golden status, Figs. 9-18, the conformance
// summary, and the coverage summary and the fuzz runs where the tree has them
// (dsn~report-pieces~1). Every piece is computed by the library functions the other commands
// call; the files are written as one set (req~core-atomic-write~1).
#include <stdlib.h>

#include <algorithm>
#include <filesystem>
#include <iostream>
#include <map>
#include <memory>
#include <optional>
#include <sstream>
#include <string>
#include <vector>
#include <CLI/CLI.hpp>

#include "andi/core/error.hpp"
#include "andi/core/html.hpp"
#include "andi/core/text_file.hpp"
#include "andi/oracle/conformance.hpp"
#include "andi/oracle/eval_registry.hpp"
#include "andi/sim/bounds_case.hpp"
#include "andi/sim/claims.hpp"
#include "andi/sim/figures.hpp"
#include "andi/sim/golden_check.hpp"
#include "andi/sim/parameters.hpp"
#include "andi/sim/scenarios.hpp"
#include "andi/trace/checker.hpp"
#include "andi/trace/report.hpp"
#include "cli/commands.hpp"
#include "cli/gnuplot.hpp"
#include "cli/renamed_options.hpp"

#ifndef ANDI_VERSION
#error "ANDI_VERSION must be defined by the build"
#endif

namespace andi::cli {
namespace {

namespace fs = std::filesystem;

struct ReportArgs {
  std::string out;
  std::string root = ".";
  bool figures = false;
  std::vector<std::string> only;  // the pieces to compute (--only); empty: all of them
};

// The pieces in the page's order, by their anchors (the names --only takes).
const std::vector<std::string> kPieceNames{"trace",   "claims",      "bounds",   "golden",
                                           "figures", "conformance", "coverage", "robustness"};

// One section of the dossier: what it is, its verdict line, the files it links (paths relative to
// DIR) and a preview of its text shown in the page.
struct Piece {
  std::string anchor;
  std::string title;
  std::string status;     // one line, with units
  bool findings = false;  // the piece found defects: the command exits 1
  std::vector<std::string> links;
  std::vector<std::string> images;  // PNG files shown in the page
  std::string preview;
};

// The dossier's files by their path relative to DIR.
using Files = std::map<std::string, std::string>;

// [impl->req~andi-report~1]
Piece trace_piece(const fs::path& root, Files& files) {
  const trace::TraceReport report = trace::trace_tree(trace::default_trace_options(root));
  files["trace/trace-matrix.md"] = trace::matrix_markdown(report);
  files["trace/trace-matrix.json"] = trace::matrix_json(report).dump(2) + "\n";
  const std::string defects = trace::defect_lines(report);
  return {"trace",
          "Traceability matrix",
          trace::summary_line(report),
          !report.ok(),
          {"trace/trace-matrix.md", "trace/trace-matrix.json"},
          {},
          defects.empty() ? "no defects\n" : defects};
}

std::size_t agreeing(const std::vector<sim::ClaimResult>& claims) {
  return static_cast<std::size_t>(std::count_if(
      claims.begin(), claims.end(), [](const sim::ClaimResult& c) { return c.verdict == sim::Verdict::agrees; }));
}

// The claims of Section VI.B on both configurations, as `andi claims` prints them; `calibrated`
// keeps the calibrated runs' logs for the figures.
// [impl->req~andi-report~1]
Piece claims_piece(sim::ClaimLogs& calibrated, Files& files) {
  const sim::ClaimLogs first_runs =
      sim::fly_claim_runs({}, [](sim::F15RunOptions& o) { sim::apply_named_configuration(o, "first-choices"); });
  calibrated = sim::fly_claim_runs();
  const std::vector<sim::ClaimResult> first = sim::evaluate_claims(first_runs),
                                      claims = sim::evaluate_claims(calibrated);
  const std::string table = sim::claims_comparison_markdown(first, claims);
  files["claims/claims.md"] = "# The paper's claims (Section VI.B) on our runs\n\n" + table;
  files["claims/claims.json"] =
      nlohmann::json{{"first-choices", sim::claims_json(first)}, {"calibrated", sim::claims_json(claims)}}.dump(2) +
      "\n";
  std::string status = std::to_string(agreeing(claims)) + " of " + std::to_string(claims.size()) +
                       " claims agree with the calibrated defaults, " + std::to_string(agreeing(first)) +
                       " with the first choices (measurements, not findings)";
  for (const auto& [label, error] : calibrated.failures) status += "; run " + label + " stopped: " + error;
  return {"claims", "The paper's claims (Section VI.B)", status, false, {"claims/claims.md", "claims/claims.json"}, {},
          table};
}

// [impl->req~andi-report~1]
Piece bounds_piece(Files& files) {
  const sim::BoundsOptions options;  // the benchmark case with known ideal weights
  const sim::BoundsReport r = sim::bounds_report(options);
  files["bounds/bounds.md"] = r.markdown;
  files["bounds/bounds.json"] = r.json.dump(2) + "\n";
  return {"bounds",
          "Theorem 1 bounds (benchmark case " + options.scenario + ")",
          "computed by andi bounds " + options.scenario + "; the F-15 cases: andi bounds sim1, andi bounds sim2",
          false,
          {"bounds/bounds.md", "bounds/bounds.json"},
          {},
          r.markdown};
}

// [impl->req~andi-report~1]
Piece golden_piece(const fs::path& root, Files& files) {
  const fs::path dir = root / "golden";
  std::string text;
  std::size_t passed = 0, failed = 0;
  std::vector<std::string> links{"golden/golden.txt"};
  for (const sim::Scenario& s : sim::scenarios()) {
    if (!fs::exists(dir / (s.name + ".approved.csv"))) continue;
    const sim::GoldenCheck g = sim::check_golden_case(s, dir);
    text += g.report();
    if (g.comparison.within()) {
      ++passed;
    } else {
      ++failed;
      const std::string received = "golden/" + s.name + ".received.csv";
      files[received] = g.received_csv;
      links.push_back(received);
      text += "  received log: " + received + " (in the dossier; the tree is not changed)\n";
    }
  }
  const std::string status = passed + failed == 0 ? "no golden files in " + dir.generic_string()
                                                  : std::to_string(passed) + " passed, " + std::to_string(failed) +
                                                        " failed (andi golden check)";
  files["golden/golden.txt"] = text + status + "\n";
  return {"golden", "Golden trajectories", status, failed > 0, links, {}, text};
}

// A temporary folder, removed with what it holds when it goes out of scope.
class ScratchFolder {
 public:
  ScratchFolder() {
    std::string pattern = (fs::temp_directory_path() / "andi-report-XXXXXX").string();
    if (::mkdtemp(pattern.data()) == nullptr) throw IoError("cannot create a temporary folder " + pattern);
    path_ = pattern;
  }
  ScratchFolder(const ScratchFolder&) = delete;
  ScratchFolder& operator=(const ScratchFolder&) = delete;
  ~ScratchFolder() {
    std::error_code ignored;
    fs::remove_all(path_, ignored);
  }
  const fs::path& path() const { return path_; }

 private:
  fs::path path_;
};

// The figures piece without --figures: gnuplot's drawing is most of the dossier's CPU time
// (dsn~report-pieces~1), so the figures are drawn only when asked for.
// [impl->dsn~report-pieces~1]
Piece figures_not_asked() {
  return {
      "figures",
      "Figures 9-18 (Section VI)",
      "not drawn: andi report --figures draws them (gnuplot, some 9 s of CPU more), or andi plot sim1, andi plot sim2",
      false,
      {},
      {},
      ""};
}

// Figs. 9-18 drawn by gnuplot from the calibrated runs' logs, in a scratch folder, and read back
// into the set (the scripts name the scratch folder, so they are not part of the dossier).
// [impl->req~andi-report~1]
Piece figures_piece(const sim::ClaimLogs& runs, Files& files) {
  Piece piece{"figures", "Figures 9-18 (Section VI)", "", false, {}, {}, ""};
  const std::optional<fs::path> gnuplot = gnuplot_or_explain("andi report");
  if (!gnuplot) {
    piece.status = "not drawn: gnuplot not found on PATH (Debian package gnuplot-nox)";
    piece.findings = true;
    return piece;
  }
  const ScratchFolder scratch;
  std::map<std::string, std::string> csv_path_by_label;
  for (const auto& [label, log] : runs.logs) {
    const fs::path csv = scratch.path() / (label + ".csv");
    write_text_file_atomically(csv, log.to_csv());
    csv_path_by_label[label] = csv.string();
  }
  std::vector<const sim::Figure*> drawable;
  std::string missing;
  for (const sim::Figure& f : sim::section_vi_figures()) {
    const std::vector<sim::FigureRun> needed = sim::runs_of(f);
    const bool all_flown = std::all_of(needed.begin(), needed.end(), [&](sim::FigureRun run) {
      return csv_path_by_label.count(sim::run_label(f.scenario, run)) > 0;
    });
    if (all_flown) {
      drawable.push_back(&f);
    } else {
      missing += (missing.empty() ? "" : ", ") + f.id;
    }
  }
  draw_figures(*gnuplot, drawable, csv_path_by_label, scratch.path(),
               [&](const sim::Figure& f, const fs::path& png, const fs::path&) {
                 const std::string name = "figures/" + f.id + ".png";
                 files[name] = read_text_file(png);
                 piece.images.push_back(name);
               });
  piece.status =
      std::to_string(drawable.size()) + " figures drawn from the calibrated runs (andi plot sim1, andi plot sim2)";
  if (!missing.empty()) {
    piece.status += "; not drawn, their runs stopped: " + missing;
    piece.findings = true;
  }
  piece.preview = "Curves: time s, angles deg, rates deg/s, nu_ad and Delta rad/s^2.\n";
  return piece;
}

// [impl->req~andi-report~1]
Piece conformance_piece(const fs::path& root, Files& files) {
  const fs::path dir = root / "golden" / "vectors";
  Piece piece{"conformance", "Conformance vectors (andi conform golden/vectors)", "", false, {}, {}, ""};
  if (!fs::is_directory(dir)) {
    piece.status = "no vector folder " + dir.generic_string();
    return piece;
  }
  std::vector<oracle::ItemConformance> items;
  for (const fs::path& file : oracle::vector_files_in(dir)) {
    const std::string source = "golden/vectors/" + file.filename().string();
    items.push_back(oracle::conform_vector_file(oracle::parse_json_text(read_text_file(file), source), source));
  }
  const std::size_t ok = static_cast<std::size_t>(
      std::count_if(items.begin(), items.end(), [](const oracle::ItemConformance& i) { return i.ok(); }));
  piece.status = std::to_string(ok) + " of " + std::to_string(items.size()) +
                 " vector files within their tolerances against the library";
  piece.findings = ok != items.size();
  piece.preview = oracle::format_conformance(items);
  files["conformance/conformance.txt"] = piece.preview;
  piece.links.push_back("conformance/conformance.txt");
  return piece;
}

// The pieces that other steps of .ci/run write, copied in where the tree has them
// (dsn~report-pieces~1): the coverage summary of .ci/coverage and the fuzz runs of tests/fuzz/run.sh.
// [impl->dsn~report-pieces~1]
Piece coverage_piece(const fs::path& root, Files& files) {
  const fs::path report = root / "build" / "coverage" / "report";
  Piece piece{"coverage", "Structural coverage (where the tree has it)", "", false, {}, {}, ""};
  for (const char* name : {"folders.md", "coverage.txt"}) {
    if (!fs::is_regular_file(report / name)) continue;
    const std::string target = std::string("coverage/") + name;
    files[target] = read_text_file(report / name);
    piece.links.push_back(target);
  }
  if (piece.links.empty()) {
    piece.status = "not in this tree: .ci/coverage writes " + report.generic_string() + "/folders.md";
    return piece;
  }
  piece.status = "copied from " + report.generic_string() + " (the last run of .ci/coverage)";
  if (files.count("coverage/folders.md") > 0) piece.preview = files["coverage/folders.md"];
  return piece;
}

// The libFuzzer summary line of a fuzz log ("Done 123 runs in 60 second(s)"), or "no summary".
std::string fuzz_summary(const std::string& log) {
  const std::size_t at = log.rfind("Done ");
  if (at == std::string::npos) return "no summary line (the run did not finish)";
  return log.substr(at, log.find('\n', at) - at);
}

// [impl->dsn~report-pieces~1]
Piece robustness_piece(const fs::path& root, Files& files) {
  const fs::path asan = root / "build" / "asan";
  Piece piece{"robustness", "Robustness: fuzz runs (where the tree has them)", "", false, {}, {}, ""};
  std::vector<fs::path> logs;
  if (fs::is_directory(asan)) {
    for (const auto& entry : fs::directory_iterator(asan)) {
      const std::string name = entry.path().filename().string();
      if (entry.is_regular_file() && name.starts_with("fuzz-") && entry.path().extension() == ".log") {
        logs.push_back(entry.path());
      }
    }
  }
  std::sort(logs.begin(), logs.end());
  if (logs.empty()) {
    piece.status = "not in this tree: tests/fuzz/run.sh writes " + asan.generic_string() + "/fuzz-<target>.log";
    return piece;
  }
  piece.preview = "| fuzz target | libFuzzer's summary |\n|---|---|\n";
  for (const fs::path& log : logs) {
    const std::string target = "robustness/" + log.filename().string();
    files[target] = read_text_file(log);
    piece.links.push_back(target);
    piece.preview += "| " + log.stem().string().substr(5) + " | " + fuzz_summary(files[target]) + " |\n";
  }
  piece.status = std::to_string(logs.size()) + " fuzz logs copied from " + asan.generic_string() +
                 " (the last run of tests/fuzz/run.sh); the bad-input table is the README's \"Robustness\"";
  return piece;
}

constexpr const char* kStyle =
    "body{font-family:sans-serif;max-width:72em;margin:1em auto;padding:0 1em;color:#222}"
    "pre{background:#f4f4f4;padding:.5em;overflow:auto;max-height:30em;font-size:85%}"
    "table{border-collapse:collapse}td,th{border:1px solid #bbb;padding:.2em .5em;text-align:left}"
    ".findings{color:#a00;font-weight:bold}.ok{color:#060;font-weight:bold}"
    "img{max-width:100%;border:1px solid #ddd}";

// Marks every image as loaded or not once the page has loaded, for the browser check.
// [impl->dsn~report-browser-check~1]
constexpr const char* kImageCheck =
    "window.addEventListener('load',function(){var broken=0,n=document.images.length;"
    "for(var i=0;i<n;i++){var im=document.images[i],ok=im.complete&&im.naturalWidth>0;"
    "im.setAttribute('data-loaded',ok?'yes':'no');if(!ok)broken++;}"
    "document.body.setAttribute('data-images-loaded',String(n-broken));"
    "document.body.setAttribute('data-images-broken',String(broken));});";

// The page: verdict, contents with each piece's status, then each piece (dsn~report-html~1).
// [impl->dsn~report-html~1]
std::string index_html(const std::vector<Piece>& pieces, const std::vector<std::string>& left_out) {
  const bool findings = std::any_of(pieces.begin(), pieces.end(), [](const Piece& p) { return p.findings; });
  std::ostringstream h;
  h << "<!DOCTYPE html>\n<html lang=\"en\">\n<head>\n<meta charset=\"utf-8\">\n<title>andi: reviewer's dossier</title>\n"
    << "<style>" << kStyle << "</style>\n</head>\n<body>\n<h1>andi " << html_escape(ANDI_VERSION)
    << ": reviewer's dossier</h1>\n";
  h << "<p class=\"" << (findings ? "findings" : "ok") << "\" id=\"verdict\">"
    << (findings ? "Findings: the pieces marked below report defects or values outside tolerance."
                 : "No findings: every piece passed.")
    << "</p>\n";
  if (!left_out.empty()) {
    h << "<p id=\"left-out\">Not computed (andi report --only):";
    for (std::size_t i = 0; i < left_out.size(); ++i) h << (i == 0 ? " " : ", ") << html_escape(left_out[i]);
    h << ".</p>\n";
  }
  h << "<table>\n<tr><th>piece</th><th>status</th></tr>\n";
  for (const Piece& p : pieces) {
    h << "<tr><td><a href=\"#" << p.anchor << "\">" << html_escape(p.title) << "</a></td><td"
      << (p.findings ? " class=\"findings\"" : "") << ">" << html_escape(p.status) << "</td></tr>\n";
  }
  h << "</table>\n";
  for (const Piece& p : pieces) {
    h << "<h2 id=\"" << p.anchor << "\">" << html_escape(p.title) << "</h2>\n<p"
      << (p.findings ? " class=\"findings\"" : "") << ">" << html_escape(p.status) << "</p>\n";
    if (!p.links.empty()) {
      h << "<p>Files:";
      for (const std::string& link : p.links)
        h << " <a href=\"" << html_escape(link) << "\">" << html_escape(link) << "</a>";
      h << "</p>\n";
    }
    if (!p.preview.empty()) h << "<pre>" << html_escape(p.preview) << "</pre>\n";
    for (const std::string& image : p.images) {
      h << "<p><a href=\"" << html_escape(image) << "\"><img src=\"" << html_escape(image) << "\" alt=\""
        << html_escape(image) << "\"></a></p>\n";
    }
  }
  h << "<script>" << kImageCheck << "</script>\n</body>\n</html>\n";
  return h.str();
}

// [impl->req~andi-report~1]
// [impl->dsn~report-only~1]
int run_report(const ReportArgs& args) {
  const fs::path out(args.out);
  if (fs::exists(out) && !fs::is_directory(out)) throw Error("report: --out-dir '" + args.out + "' is not a folder");
  const fs::path root(args.root);
  Files files;
  std::vector<Piece> pieces;
  const auto done = [&pieces](Piece p) {
    std::cout << p.anchor << ": " << p.status << "\n";
    pieces.push_back(std::move(p));
  };
  // --only (dsn~report-only~1): the pieces left out are named in the page and on stdout.
  const auto wanted = [&args](const std::string& name) {
    return args.only.empty() || std::find(args.only.begin(), args.only.end(), name) != args.only.end();
  };
  std::vector<std::string> left_out;
  for (const std::string& name : kPieceNames) {
    if (!wanted(name)) {
      std::cout << name << ": not computed (--only)\n";
      left_out.push_back(name);
    }
  }
  if (wanted("trace")) done(trace_piece(root, files));
  sim::ClaimLogs calibrated;
  const bool draw = args.figures && wanted("figures");
  if (wanted("claims")) {
    done(claims_piece(calibrated, files));
  } else if (draw) {
    calibrated = sim::fly_claim_runs();  // the figures' runs without the claims piece
  }
  if (wanted("bounds")) done(bounds_piece(files));
  if (wanted("golden")) done(golden_piece(root, files));
  if (wanted("figures")) done(draw ? figures_piece(calibrated, files) : figures_not_asked());
  if (wanted("conformance")) done(conformance_piece(root, files));
  if (wanted("coverage")) done(coverage_piece(root, files));
  if (wanted("robustness")) done(robustness_piece(root, files));
  files["index.html"] = index_html(pieces, left_out);
  // Every relative reference of the page is a file of the set (dsn~report-html~1).
  for (const std::string& ref : relative_file_references(files["index.html"])) {
    if (files.count(ref) == 0) throw Error("report: index.html links '" + ref + "', which the dossier does not hold");
  }
  std::vector<TextFile> set;
  for (const auto& [name, content] : files) set.push_back({out / name, content});
  write_text_files_atomically(set);
  const bool findings = std::any_of(pieces.begin(), pieces.end(), [](const Piece& p) { return p.findings; });
  std::cout << "report: " << (out / "index.html").generic_string() << " and " << files.size() - 1 << " files; "
            << (findings ? "findings (see the top of the page)" : "no findings") << "\n";
  return findings ? kExitFindings : kExitOk;
}

}  // namespace

void add_report_command(CLI::App& app, int& exit_code) {
  auto args = std::make_shared<ReportArgs>();
  CLI::App* sub = app.add_subcommand(
      "report",
      "Write the reviewer's dossier into --out-dir: index.html (self-contained) linking the trace matrix, the claims\n"
      "table, the benchmark's Theorem 1 report, the golden status, the conformance summary, Figs. 9-18 with --figures,\n"
      "and the coverage summary (build/coverage/report) and fuzz logs (build/asan) where the tree has them.\n"
      "Exit 1 when a piece has findings (trace defects, a golden case or a vector outside tolerance); the\n"
      "dossier is written all the same and says so at the top. CPU time: README, \"The dossier\".");
  // Required, checked in the callback: required() on the new spelling would refuse the old one.
  const RenamedOption out =
      add_renamed_option(*sub, "--out-dir", "--out", args->out,
                         "Folder of the dossier (required; created; files of the same names are replaced)");
  sub->add_option("--root", args->root, "Repository top holding spec/ and golden/ (default: .)");
  sub->add_flag("--figures", args->figures,
                "Also draw Figs. 9-18 from the calibrated claims runs with gnuplot (Debian package gnuplot-nox)");
  sub->add_option("--only", args->only,
                  "Compute only these pieces, comma-separated (trace, claims, bounds, golden, figures, conformance,\n"
                  "coverage, robustness); the page names the others as not computed (default: all)")
      ->delimiter(',')
      ->check(CLI::IsMember(kPieceNames));
  sub->footer(
      "Example:\n  andi report --out-dir build/report               then open build/report/index.html\n"
      "  andi report --figures --out-dir build/report     the same with Figs. 9-18\n"
      "  andi report --only trace --out-dir build/trace   the traceability matrix alone (a tenth of a second)");
  sub->callback([args, out, &exit_code] {
    if (out.count() == 0) throw CLI::RequiredError(out.current->get_name());
    exit_code = run_report(*args);
  });
}

}  // namespace andi::cli
