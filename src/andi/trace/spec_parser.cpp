#include "andi/trace/spec_parser.hpp"

#include <algorithm>
#include <optional>
#include <regex>
#include <set>

#include "andi/core/text_file.hpp"

namespace andi::trace {
namespace {

std::string_view trim(std::string_view s) {
  const auto begin = s.find_first_not_of(" \t\r");
  if (begin == std::string_view::npos) return {};
  const auto end = s.find_last_not_of(" \t\r");
  return s.substr(begin, end - begin + 1);
}

std::vector<std::string_view> split_lines(std::string_view text) {
  std::vector<std::string_view> lines;
  std::size_t start = 0;
  while (start <= text.size()) {
    const auto end = text.find('\n', start);
    if (end == std::string_view::npos) {
      if (start < text.size()) lines.push_back(text.substr(start));
      break;
    }
    lines.push_back(text.substr(start, end - start));
    start = end + 1;
  }
  return lines;
}

bool starts_with_keyword(std::string_view line, std::string_view keyword, std::string_view& rest) {
  if (line.substr(0, keyword.size()) != keyword) return false;
  rest = trim(line.substr(keyword.size()));
  return true;
}

struct Heading {
  int level = 0;
  std::string text;
};

std::optional<Heading> parse_heading(std::string_view line) {
  std::size_t level = 0;
  while (level < line.size() && line[level] == '#') ++level;
  if (level == 0 || level > 6 || level >= line.size() || line[level] != ' ') return std::nullopt;
  return Heading{static_cast<int>(level), std::string(trim(line.substr(level)))};
}

// A line holding only a backticked token with a '~' in it: meant as an item ID.
std::optional<std::string_view> item_line_candidate(std::string_view line) {
  const std::string_view t = trim(line);
  if (t.size() < 3 || t.front() != '`' || t.back() != '`') return std::nullopt;
  const std::string_view inner = t.substr(1, t.size() - 2);
  if (inner.find('~') == std::string_view::npos || inner.find('`') != std::string_view::npos) {
    return std::nullopt;
  }
  return inner;
}

class Parser {
 public:
  explicit Parser(std::string file) : file_(std::move(file)) {}

  SpecParse run(std::string_view text) {
    const auto lines = split_lines(text);
    for (std::size_t i = 0; i < lines.size(); ++i) line(lines[i], static_cast<int>(i + 1));
    close_item();
    return std::move(result_);
  }

 private:
  void defect(int line, std::string message) {
    result_.defects.push_back({DefectKind::malformed_item, {file_, line}, std::move(message)});
  }

  void close_item() {
    if (current_) result_.items.push_back(std::move(*current_));
    current_.reset();
    in_depends_ = false;
  }

  void line(std::string_view raw, int number) {
    const std::string_view text = trim(raw);
    if (text.substr(0, 3) == "```" || text.substr(0, 3) == "~~~") {
      in_fence_ = !in_fence_;
      return;
    }
    if (in_fence_) return;

    if (const auto heading = parse_heading(raw)) {
      if (current_ && heading->level <= item_level_) close_item();
      last_heading_ = *heading;
      heading_used_ = false;
      in_depends_ = false;
      return;
    }
    if (const auto candidate = item_line_candidate(raw)) {
      start_item(*candidate, number);
      return;
    }
    if (!current_) return;

    if (in_depends_) {
      if (text.size() >= 2 && (text[0] == '*' || text[0] == '-' || text[0] == '+') && text[1] == ' ') {
        depends_entry(trim(text.substr(2)), number);
        return;
      }
      in_depends_ = false;
    }
    std::string_view rest;
    if (starts_with_keyword(text, "Needs:", rest)) {
      needs_line(rest, number);
    } else if (starts_with_keyword(text, "Status:", rest)) {
      status_line(rest, number);
    } else if (starts_with_keyword(text, "Depends:", rest)) {
      if (!rest.empty()) defect(number, "Depends: takes its entries on the following '* ' lines");
      in_depends_ = true;
    } else if (starts_with_keyword(text, "Rationale:", rest)) {
      current_->has_rationale = true;
    }
  }

  void start_item(std::string_view candidate, int number) {
    close_item();
    const auto id = parse_item_id(candidate);
    if (!id) {
      defect(number,
             "'" + std::string(candidate) + "' is not a valid item ID (expected type~name~revision, e.g. req~eq13~1)");
      return;
    }
    if (!is_spec_item_type(id->type)) {
      defect(number, "item '" + id->str() + "' has artifact type '" + id->type + "'; spec items are 'req' or 'dsn'");
      return;
    }
    if (!last_heading_ || heading_used_) {
      defect(number, "item '" + id->str() + "' has no heading of its own above its ID line");
    }
    current_ = SpecItem{};
    current_->id = *id;
    current_->title = last_heading_ ? last_heading_->text : std::string();
    current_->where = {file_, number};
    item_level_ = last_heading_ ? last_heading_->level : 0;
    heading_used_ = true;
  }

  void needs_line(std::string_view rest, int number) {
    if (current_->has_needs_line) {
      defect(number, "item '" + current_->id.str() + "' has a second Needs: line");
      return;
    }
    current_->has_needs_line = true;
    std::size_t start = 0;
    while (start <= rest.size()) {
      auto end = rest.find(',', start);
      if (end == std::string_view::npos) end = rest.size();
      const std::string need(trim(rest.substr(start, end - start)));
      if (!is_coverage_type(need)) {
        defect(number, "item '" + current_->id.str() + "' needs unknown coverage type '" + need +
                           "' (known: impl, utest, proof, itest)");
      } else if (std::find(current_->needs.begin(), current_->needs.end(), need) == current_->needs.end()) {
        current_->needs.push_back(need);
      }
      start = end + 1;
    }
  }

  void status_line(std::string_view rest, int number) {
    if (rest == "draft") {
      current_->draft = true;
    } else if (rest != "approved") {
      defect(number,
             "item '" + current_->id.str() + "' has status '" + std::string(rest) + "' (known: draft, approved)");
    }
  }

  void depends_entry(std::string_view entry, int number) {
    if (const auto id = parse_item_id(entry); id && is_spec_item_type(id->type)) {
      current_->depends.push_back(*id);
    } else {
      defect(number, "Depends entry '" + std::string(entry) + "' of item '" + current_->id.str() +
                         "' is not a valid req or dsn item ID");
    }
  }

  std::string file_;
  SpecParse result_;
  std::optional<SpecItem> current_;
  std::optional<Heading> last_heading_;
  bool heading_used_ = false;
  int item_level_ = 0;
  bool in_fence_ = false;
  bool in_depends_ = false;
};

}  // namespace

// [impl->req~trace-spec-syntax~1]
SpecParse parse_spec_text(std::string_view text, const std::string& file) { return Parser(file).run(text); }

SpecParse parse_spec_tree(const std::filesystem::path& root, const std::filesystem::path& spec_dir) {
  std::vector<std::filesystem::path> files;
  for (const auto& entry : std::filesystem::recursive_directory_iterator(spec_dir)) {
    if (entry.is_regular_file() && entry.path().extension() == ".md") files.push_back(entry.path());
  }
  std::sort(files.begin(), files.end());
  SpecParse all;
  for (const auto& path : files) {
    auto one = parse_spec_text(read_text_file(path), std::filesystem::relative(path, root).generic_string());
    std::move(one.items.begin(), one.items.end(), std::back_inserter(all.items));
    std::move(one.defects.begin(), one.defects.end(), std::back_inserter(all.defects));
  }
  return all;
}

// [impl->req~trace-index~1]
std::vector<std::string> read_index_ids(std::string_view index_markdown) {
  static const std::regex table_row(R"(^\|\s*([A-Za-z][A-Za-z0-9-]*)(?:\s*\.\.\s*([A-Za-z][A-Za-z0-9-]*))?\s*\|)");
  static const std::regex suggested(R"(suggested ID `([A-Za-z][A-Za-z0-9-]*)`)");
  static const std::regex prefixed_number(R"(^([A-Za-z]+)([0-9]+)$)");
  std::set<std::string> ids;
  for (const auto line_view : split_lines(index_markdown)) {
    const std::string line(line_view);
    std::smatch m;
    if (std::regex_search(line, m, table_row)) {
      const std::string first = m[1];
      if (first == "ID") continue;  // a header row
      if (!m[2].matched) {
        ids.insert(first);
        continue;
      }
      std::smatch a;
      std::smatch b;
      const std::string last = m[2];
      if (std::regex_match(first, a, prefixed_number) && std::regex_match(last, b, prefixed_number) && a[1] == b[1]) {
        for (int k = std::stoi(a[2]); k <= std::stoi(b[2]); ++k) ids.insert(a[1].str() + std::to_string(k));
      } else {
        ids.insert(first);
        ids.insert(last);
      }
    }
    for (auto it = std::sregex_iterator(line.begin(), line.end(), suggested); it != std::sregex_iterator(); ++it) {
      ids.insert((*it)[1]);
    }
  }
  return {ids.begin(), ids.end()};
}

}  // namespace andi::trace
