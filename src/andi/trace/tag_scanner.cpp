#include "andi/trace/tag_scanner.hpp"

#include <algorithm>

#include "andi/core/text_file.hpp"

namespace andi::trace {
namespace {

bool is_word_char(char c) {
  return (c >= 'a' && c <= 'z') || (c >= 'A' && c <= 'Z') || (c >= '0' && c <= '9') || c == '_';
}

constexpr std::size_t kMaxTagLength = 200;

std::string quoted_bracket(std::string_view segment, bool closed) {
  return "'[" + std::string(segment) + (closed ? "]'" : "' (no closing bracket on the line)");
}

}  // namespace

// [impl->req~trace-tag-syntax~1]
TagScan scan_tags_text(std::string_view text, const std::string& file) {
  TagScan scan;
  int line = 1;
  std::size_t line_counted_to = 0;
  for (std::size_t open = text.find('['); open != std::string_view::npos; open = text.find('[', open + 1)) {
    std::size_t word_end = open + 1;
    while (word_end < text.size() && is_word_char(text[word_end])) ++word_end;
    if (word_end == open + 1) continue;

    std::size_t end = text.find_first_of("]\n", open + 1);
    if (end == std::string_view::npos) end = text.size();
    const bool closed = end < text.size() && text[end] == ']';
    const std::string_view segment = text.substr(open + 1, std::min(end - open - 1, kMaxTagLength));
    const auto arrow = segment.find("->");
    if (arrow == std::string_view::npos) continue;

    line += static_cast<int>(std::count(text.begin() + static_cast<std::ptrdiff_t>(line_counted_to),
                                        text.begin() + static_cast<std::ptrdiff_t>(open), '\n'));
    line_counted_to = open;

    const std::string_view left = segment.substr(0, arrow);
    const std::string_view right = segment.substr(arrow + 2);
    const std::string_view type = text.substr(open + 1, word_end - open - 1);
    const SourceLocation where{file, line};

    if (!is_coverage_type(type)) {
      if (right.substr(0, 4) == "req~" || right.substr(0, 4) == "dsn~") {
        scan.defects.push_back({DefectKind::malformed_tag, where,
                                "unknown coverage type '" + std::string(type) + "' in tag " +
                                    quoted_bracket(segment, closed) + " (known: impl, utest, proof, itest)"});
      }
      continue;
    }
    const bool left_ok = left == type || (parse_item_id(left) && parse_item_id(left)->type == type);
    const auto target = parse_item_id(right);
    if (!closed || !left_ok || !target || !is_spec_item_type(target->type)) {
      scan.defects.push_back({DefectKind::malformed_tag, where,
                              "malformed coverage tag " + quoted_bracket(segment, closed) + ": expected '[" +
                                  std::string(type) + "->req~name~1]' or '[" + std::string(type) + "->dsn~name~1]'"});
      continue;
    }
    scan.tags.push_back({std::string(type), *target, where});
  }
  return scan;
}

// [impl->dsn~trace-ignore-marker~1]
TreeScan scan_tag_tree(const std::filesystem::path& root, const std::vector<std::string>& dirs) {
  namespace fs = std::filesystem;
  TreeScan tree;
  std::vector<fs::path> files;
  for (const auto& dir : dirs) {
    const fs::path top = root / dir;
    if (!fs::is_directory(top)) continue;
    if (fs::exists(top / kIgnoreMarker)) {
      tree.skipped_dirs.push_back(fs::relative(top, root).generic_string());
      continue;
    }
    for (auto it = fs::recursive_directory_iterator(top); it != fs::recursive_directory_iterator(); ++it) {
      if (it->is_directory() && fs::exists(it->path() / kIgnoreMarker)) {
        tree.skipped_dirs.push_back(fs::relative(it->path(), root).generic_string());
        it.disable_recursion_pending();
      } else if (it->is_regular_file() && it->path().filename() != kIgnoreMarker) {
        files.push_back(it->path());
      }
    }
  }
  std::sort(files.begin(), files.end());
  std::sort(tree.skipped_dirs.begin(), tree.skipped_dirs.end());
  for (const auto& path : files) {
    const std::string content = read_text_file(path);
    if (looks_binary(content)) continue;
    ++tree.files_scanned;
    auto one = scan_tags_text(content, fs::relative(path, root).generic_string());
    std::move(one.tags.begin(), one.tags.end(), std::back_inserter(tree.found.tags));
    std::move(one.defects.begin(), one.defects.end(), std::back_inserter(tree.found.defects));
  }
  return tree;
}

}  // namespace andi::trace
