#include "andi/sim/report_document.hpp"

#include <cmath>

#include "andi/core/error.hpp"
#include "andi/core/number_text.hpp"

namespace andi::sim {
namespace {

std::string verdict_markdown(const ReportVerdict& r) {
  const stability::Verdict& v = r.verdict;
  const std::string outcome = stability::outcome_name(v.outcome);
  const bool margin = std::isfinite(v.margin);
  switch (r.text) {
    case VerdictText::outcome_detail: return outcome + ": " + v.detail;
    case VerdictText::outcome_margin_detail:
      return outcome + (margin ? " (margin " + report_number(v.margin) + ")" : "") + ": " + v.detail;
    case VerdictText::outcome_margin: return outcome + (margin ? " (" + report_number(v.margin) + ")" : "");
  }
  return outcome;
}

struct ValueMarkdown {
  std::string operator()(double v) const { return report_number(v); }
  std::string operator()(const std::optional<double>& v) const { return report_number(v); }
  std::string operator()(const ReportOptional& v) const { return v.value ? report_number(*v.value) : v.if_absent; }
  std::string operator()(const Eigen::VectorXd& v) const { return report_number(v); }
  std::string operator()(std::int64_t v) const { return std::to_string(v); }
  std::string operator()(std::uint64_t v) const { return std::to_string(v); }
  std::string operator()(const std::string& v) const { return v; }
  std::string operator()(const ReportFlag& v) const { return v.value ? v.if_true : v.if_false; }
  std::string operator()(const ReportVerdict& v) const { return verdict_markdown(v); }
  std::string operator()(const nlohmann::json&) const {
    throw Error("report document: a JSON value has no Markdown; put it in a record");
  }
};

struct ValueJson {
  nlohmann::json operator()(double v) const { return v; }
  nlohmann::json operator()(const std::optional<double>& v) const { return optional_json(v); }
  nlohmann::json operator()(const ReportOptional& v) const { return optional_json(v.value); }
  nlohmann::json operator()(const Eigen::VectorXd& v) const { return to_vector(v); }
  nlohmann::json operator()(std::int64_t v) const { return v; }
  nlohmann::json operator()(std::uint64_t v) const { return v; }
  nlohmann::json operator()(const std::string& v) const { return v; }
  nlohmann::json operator()(const ReportFlag& v) const { return v.value; }
  nlohmann::json operator()(const ReportVerdict& v) const { return verdict_json(v.verdict); }
  nlohmann::json operator()(const nlohmann::json& v) const { return v; }
};

std::string text_markdown(const ReportText& t) {
  std::string out;
  for (const ReportInline& part : t.parts) {
    if (const auto* s = std::get_if<std::string>(&part)) {
      out += *s;
    } else {
      out += std::visit(ValueMarkdown{}, std::get<ReportFact>(part).value);
    }
  }
  return out;
}

std::string markdown_table_row(const std::vector<std::string>& cells) {
  std::string out = "|";
  for (const std::string& c : cells) out.append(" ").append(c).append(" |");
  return out + "\n";
}

struct BlockMarkdownText {
  std::string operator()(const ReportHeading& h) const {
    return std::string(static_cast<std::size_t>(h.level), '#') + " " + text_markdown(h.text) + "\n";
  }
  std::string operator()(const ReportParagraph& p) const { return text_markdown(p.text) + "\n"; }
  std::string operator()(const ReportList& l) const {
    std::string out;
    for (const ReportText& item : l.items) out.append("- ").append(text_markdown(item)).append("\n");
    return out;
  }
  std::string operator()(const ReportCode& c) const { return "```\n" + c.text + "```\n"; }
  std::string operator()(const ReportTable& t) const {
    std::vector<std::string> header;
    for (const ReportText& cell : t.header) header.push_back(text_markdown(cell));
    std::string out = markdown_table_row(header) + "|";
    for (std::size_t i = 0; i < t.header.size(); ++i) out += "---|";
    out += "\n";
    for (const std::vector<ReportText>& row : t.rows) {
      std::vector<std::string> cells;
      for (const ReportText& cell : row) cells.push_back(text_markdown(cell));
      out += markdown_table_row(cells);
    }
    return out;
  }
  std::string operator()(const ReportRecord&) const { return ""; }
};

// The JSON node at a dotted key, made on the way (an all-digit segment indexes a list).
nlohmann::json& report_json_node(nlohmann::json& root, const std::string& key) {
  nlohmann::json* node = &root;
  std::size_t start = 0;
  while (true) {
    const std::size_t dot = key.find('.', start);
    const std::string segment = key.substr(start, dot == std::string::npos ? std::string::npos : dot - start);
    if (segment.empty()) throw Error("report document: an empty segment in the key '" + key + "'");
    if (segment.find_first_not_of("0123456789") == std::string::npos) {
      if (node->is_null()) *node = nlohmann::json::array();
      node = &(*node)[std::stoul(segment)];
    } else {
      node = &(*node)[segment];
    }
    if (dot == std::string::npos) return *node;
    start = dot + 1;
  }
}

void put_fact(nlohmann::json& root, const ReportFact& f) {
  if (f.key.empty()) return;
  nlohmann::json& node = report_json_node(root, f.key);
  const nlohmann::json value = std::visit(ValueJson{}, f.value);
  if (!node.is_null() && node != value) throw Error("report document: two facts give '" + f.key + "' different values");
  node = value;
}

void put_text_facts(nlohmann::json& root, const ReportText& t) {
  for (const ReportInline& part : t.parts)
    if (const auto* f = std::get_if<ReportFact>(&part)) put_fact(root, *f);
}

}  // namespace

ReportText& operator<<(ReportText& t, std::string s) {
  t.parts.emplace_back(std::move(s));
  return t;
}

ReportText& operator<<(ReportText& t, ReportFact f) {
  t.parts.emplace_back(std::move(f));
  return t;
}

void ReportFactSet::add(ReportFact f) {
  facts_.push_back(std::move(f));
  taken_.push_back(false);
}

ReportFact ReportFactSet::take(const std::string& key) {
  for (std::size_t i = 0; i < facts_.size(); ++i) {
    if (facts_[i].key != key) continue;
    if (taken_[i]) throw Error("report document: the fact '" + key + "' is placed twice");
    taken_[i] = true;
    return facts_[i];
  }
  throw Error("report document: no fact '" + key + "'");
}

ReportRecord ReportFactSet::rest() const {
  ReportRecord out;
  for (std::size_t i = 0; i < facts_.size(); ++i)
    if (!taken_[i]) out.facts.push_back(facts_[i]);
  return out;
}

// [impl->req~bounds-report~1]
std::string report_markdown(const ReportDocument& d) {
  std::string out;
  for (const ReportBlock& b : d.blocks) {
    const std::string text = std::visit(BlockMarkdownText{}, b);
    if (text.empty()) continue;
    if (!out.empty()) out += "\n";
    out += text;
  }
  if (d.trailing_blank_line) out += "\n";
  return out;
}

// [impl->req~bounds-report~1]
nlohmann::json report_json(const ReportDocument& d) {
  nlohmann::json out = nlohmann::json::object();
  for (const ReportBlock& b : d.blocks) {
    if (const auto* h = std::get_if<ReportHeading>(&b)) put_text_facts(out, h->text);
    if (const auto* p = std::get_if<ReportParagraph>(&b)) put_text_facts(out, p->text);
    if (const auto* l = std::get_if<ReportList>(&b))
      for (const ReportText& item : l->items) put_text_facts(out, item);
    if (const auto* t = std::get_if<ReportTable>(&b)) {
      for (const ReportText& cell : t->header) put_text_facts(out, cell);
      for (const auto& row : t->rows)
        for (const ReportText& cell : row) put_text_facts(out, cell);
    }
    if (const auto* r = std::get_if<ReportRecord>(&b))
      for (const ReportFact& f : r->facts) put_fact(out, f);
  }
  return out;
}

std::string report_number(double v) { return six_digits(v); }

std::string report_number(const std::optional<double>& v) { return v ? report_number(*v) : std::string("none"); }

std::string report_number(const Eigen::VectorXd& v) {
  std::string s = "(";
  for (Eigen::Index i = 0; i < v.size(); ++i) s += (i ? ", " : "") + report_number(v(i));
  return s + ")";
}

nlohmann::json optional_json(const std::optional<double>& v) {
  return v ? nlohmann::json(*v) : nlohmann::json(nullptr);
}

std::vector<double> to_vector(const Eigen::VectorXd& v) { return {v.data(), v.data() + v.size()}; }

nlohmann::json verdict_json(const stability::Verdict& v) {
  return {{"outcome", stability::outcome_name(v.outcome)},
          {"margin", std::isfinite(v.margin) ? nlohmann::json(v.margin) : nlohmann::json(nullptr)},
          {"detail", v.detail}};
}

}  // namespace andi::sim
