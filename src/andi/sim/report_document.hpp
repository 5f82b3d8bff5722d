#pragma once
// The bounds reports (req~bounds-report~1) as one neutral document: computed results become
// facts once, and one Markdown and one JSON formatter write them, so a number cannot read
// differently in the two outputs.
#include <Eigen/Core>
#include <cstdint>
#include <nlohmann/json.hpp>
#include <optional>
#include <string>
#include <type_traits>
#include <variant>
#include <vector>

#include "andi/stability/theorem1.hpp"

namespace andi::sim {

// A number in the bounds reports: 6 significant digits; an absent value is "none".
std::string report_number(double v);
std::string report_number(const std::optional<double>& v);
std::string report_number(const Eigen::VectorXd& v);  // "(a, b, ...)"

// JSON of the bounds reports (andi bounds, wing rock and F-15): an absent value is null; a vector
// as a list; a verdict as {outcome, margin (null unless finite), detail}.
nlohmann::json optional_json(const std::optional<double>& v);
std::vector<double> to_vector(const Eigen::VectorXd& v);
nlohmann::json verdict_json(const stability::Verdict& v);

// A yes/no fact: a boolean in JSON, one of two phrases in Markdown.
struct ReportFlag {
  bool value = false;
  std::string if_true, if_false;
};

// A number that may be absent, with the Markdown's words for its absence ("not converged
// (status)"); null in JSON.
struct ReportOptional {
  std::optional<double> value;
  std::string if_absent;
};

// How a verdict reads in Markdown; in JSON it is always verdict_json.
enum class VerdictText {
  outcome_detail,         // "holds: detail"
  outcome_margin_detail,  // "holds (margin 0.1): detail", the margin only when finite
  outcome_margin,         // "holds (0.1)", the margin only when finite
};
struct ReportVerdict {
  stability::Verdict verdict;
  VerdictText text = VerdictText::outcome_detail;
};

// A fact's value, held once. Markdown: report_number for numbers ("none" when absent), decimal
// integers, text as is. JSON: a number or null, an integer, a string. A JSON value is for the
// parts of the JSON the Markdown does not show (lists of Ipopt statuses and the like); the
// Markdown formatter refuses it.
using ReportValue = std::variant<double, std::optional<double>, ReportOptional, Eigen::VectorXd, std::int64_t,
                                 std::uint64_t, std::string, ReportFlag, ReportVerdict, nlohmann::json>;

// A value and where it goes in the JSON: a dotted path ("direct.c_star"), an all-digit segment
// an index into a list ("runs.0.seed"); an empty key: Markdown only.
struct ReportFact {
  std::string key;
  ReportValue value;
};

template <class T>
ReportValue report_value(const T& v) {
  if constexpr (std::is_same_v<T, bool>) {
    return ReportFlag{v, "yes", "no"};
  } else if constexpr (std::is_integral_v<T> && std::is_signed_v<T>) {
    return static_cast<std::int64_t>(v);
  } else if constexpr (std::is_integral_v<T>) {
    return static_cast<std::uint64_t>(v);
  } else if constexpr (std::is_convertible_v<T, std::string> && !std::is_same_v<T, nlohmann::json>) {
    return std::string(v);
  } else {
    return ReportValue(v);
  }
}
template <class T>
ReportFact fact(std::string key, const T& v) {
  return {std::move(key), report_value(v)};
}
// A Markdown-only value.
template <class T>
ReportFact shown(const T& v) {
  return {"", report_value(v)};
}

// A run of text and facts: a paragraph, a table cell, a list item.
using ReportInline = std::variant<std::string, ReportFact>;
struct ReportText {
  std::vector<ReportInline> parts;
  ReportText() = default;
  ReportText(const char* s) : parts{std::string(s)} {}  // NOLINT: text reads as text
  ReportText(std::string s) : parts{std::move(s)} {}    // NOLINT
  ReportText(ReportFact f) : parts{std::move(f)} {}     // NOLINT
};
ReportText& operator<<(ReportText& t, std::string s);
ReportText& operator<<(ReportText& t, ReportFact f);
inline ReportText& operator<<(ReportText& t, const char* s) { return t << std::string(s); }

struct ReportHeading {
  int level = 1;
  ReportText text;
};
struct ReportParagraph {
  ReportText text;
};
struct ReportList {  // "- item" lines
  std::vector<ReportText> items;
};
struct ReportCode {  // a fenced block, Markdown only
  std::string text;  // ends with a newline
};
struct ReportTable {
  std::vector<ReportText> header;
  std::vector<std::vector<ReportText>> rows;
};
// Facts the Markdown does not show (the JSON's detail).
struct ReportRecord {
  std::vector<ReportFact> facts;
};
// Facts made together (the fields of one JSON object) and placed one by one: those the Markdown
// shows into its text (take), the others into a record (rest).
class ReportFactSet {
 public:
  void add(ReportFact f);
  ReportFact take(const std::string& key);  // throws andi::Error when absent or already taken
  ReportRecord rest() const;                // the facts not taken, in the order added

 private:
  std::vector<ReportFact> facts_;
  std::vector<bool> taken_;
};

using ReportBlock = std::variant<ReportHeading, ReportParagraph, ReportList, ReportCode, ReportTable, ReportRecord>;

struct ReportDocument {
  std::vector<ReportBlock> blocks;   // in the Markdown's order
  bool trailing_blank_line = false;  // the Markdown ends with an empty line
};

// One line per block line, an empty line between blocks (a record writes nothing).
std::string report_markdown(const ReportDocument& d);
// Every keyed fact at its key; throws andi::Error when two facts give one key different values.
nlohmann::json report_json(const ReportDocument& d);

}  // namespace andi::sim
