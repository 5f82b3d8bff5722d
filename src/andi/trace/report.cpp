#include "andi/trace/report.hpp"

#include <algorithm>

namespace andi::trace {
namespace {

std::string location(const SourceLocation& where) { return where.line > 0 ? where.str() : where.file; }

std::string escape_cell(std::string text) {
  std::string out;
  for (char c : text) out += (c == '|') ? std::string("\\|") : std::string(1, c);
  return out;
}

std::size_t draft_count(const TraceReport& report) {
  return static_cast<std::size_t>(
      std::count_if(report.items.begin(), report.items.end(), [](const ItemReport& e) { return e.item.draft; }));
}

}  // namespace

std::string summary_line(const TraceReport& report) {
  const std::size_t drafts = draft_count(report);
  return std::to_string(report.items.size()) + " items (" + std::to_string(report.items.size() - drafts) +
         " approved, " + std::to_string(drafts) + " draft), " + std::to_string(report.tag_count) + " tags in " +
         std::to_string(report.files_scanned) + " files, " + std::to_string(report.defects.size()) +
         (report.defects.size() == 1 ? " defect" : " defects");
}

std::string defect_lines(const TraceReport& report) {
  std::string out;
  for (const auto& d : report.defects) {
    out += location(d.where) + ": " + std::string(defect_kind_name(d.kind)) + ": " + d.message + "\n";
  }
  return out;
}

// [impl->req~trace-matrix~1]
std::string matrix_markdown(const TraceReport& report) {
  std::string md = "# Traceability matrix\n\nWritten by `andi trace`. " + summary_line(report) + ".\n\n";
  if (!report.skipped_dirs.empty()) {
    md += "Folders not scanned (they hold the marker file `" + std::string(kIgnoreMarker) + "`):";
    for (const auto& dir : report.skipped_dirs) md += " `" + dir + "`";
    md += ".\n\n";
  }
  if (!report.defects.empty()) {
    md += "## Defects\n\n";
    for (const auto& d : report.defects) {
      md += "- `" + location(d.where) + "` " + std::string(defect_kind_name(d.kind)) + ": " + escape_cell(d.message) +
            "\n";
    }
    md += "\n";
  }
  md += "## Items\n\n| item | title | status | needs |";
  for (const auto& type : coverage_types()) md += " " + type + " |";
  md += " missing |\n|---|---|---|---|";
  for (std::size_t i = 0; i < coverage_types().size(); ++i) md += "---|";
  md += "---|\n";
  for (const auto& entry : report.items) {
    const SpecItem& item = entry.item;
    std::string needs;
    for (const auto& n : item.needs) needs += (needs.empty() ? "" : ", ") + n;
    md += "| `" + item.id.str() + "` (" + location(item.where) + ") | " + escape_cell(item.title) + " | " +
          (item.draft ? "draft" : "approved") + " | " + needs + " |";
    for (const auto& type : coverage_types()) {
      std::string cell;
      if (const auto it = entry.coverage.find(type); it != entry.coverage.end()) {
        for (const auto& where : it->second) cell += (cell.empty() ? "" : "<br>") + location(where);
      }
      md += " " + cell + " |";
    }
    std::string missing;
    for (const auto& m : entry.missing) missing += (missing.empty() ? "" : ", ") + m;
    md += " " + missing + " |\n";
  }
  return md;
}

nlohmann::json matrix_json(const TraceReport& report) {
  nlohmann::json items = nlohmann::json::array();
  for (const auto& entry : report.items) {
    const SpecItem& item = entry.item;
    nlohmann::json coverage = nlohmann::json::object();
    for (const auto& [type, places] : entry.coverage) {
      nlohmann::json list = nlohmann::json::array();
      for (const auto& where : places) list.push_back(location(where));
      coverage[type] = list;
    }
    nlohmann::json depends = nlohmann::json::array();
    for (const auto& dep : item.depends) depends.push_back(dep.str());
    items.push_back({{"id", item.id.str()},
                     {"title", item.title},
                     {"status", item.draft ? "draft" : "approved"},
                     {"file", item.where.file},
                     {"line", item.where.line},
                     {"needs", item.needs},
                     {"depends", depends},
                     {"coverage", coverage},
                     {"missing", entry.missing}});
  }
  nlohmann::json defects = nlohmann::json::array();
  for (const auto& d : report.defects) {
    defects.push_back(
        {{"kind", defect_kind_name(d.kind)}, {"file", d.where.file}, {"line", d.where.line}, {"message", d.message}});
  }
  const std::size_t drafts = draft_count(report);
  return {{"summary",
           {{"items", report.items.size()},
            {"approved", report.items.size() - drafts},
            {"draft", drafts},
            {"tags", report.tag_count},
            {"files_scanned", report.files_scanned},
            {"defects", report.defects.size()}}},
          {"skipped_dirs", report.skipped_dirs},
          {"defects", defects},
          {"items", items}};
}

}  // namespace andi::trace
