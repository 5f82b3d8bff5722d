#include "andi/core/html.hpp"

#include <algorithm>

namespace andi {

// [impl->dsn~report-html~1]
std::string html_escape(std::string_view text) {
  std::string out;
  out.reserve(text.size());
  for (char c : text) {
    switch (c) {
      case '&': out += "&amp;"; break;
      case '<': out += "&lt;"; break;
      case '>': out += "&gt;"; break;
      case '"': out += "&quot;"; break;
      case '\'': out += "&#39;"; break;
      default: out += c;
    }
  }
  return out;
}

namespace {

// The inverse of html_escape on an attribute value.
std::string html_unescape(std::string_view text) {
  static constexpr std::pair<std::string_view, char> kReferences[] = {
      {"&amp;", '&'}, {"&lt;", '<'}, {"&gt;", '>'}, {"&quot;", '"'}, {"&#39;", '\''}};
  std::string out;
  for (std::size_t i = 0; i < text.size();) {
    bool replaced = false;
    for (const auto& [reference, c] : kReferences) {
      if (text.substr(i, reference.size()) == reference) {
        out += c;
        i += reference.size();
        replaced = true;
        break;
      }
    }
    if (!replaced) out += text[i++];
  }
  return out;
}

// A reference with a scheme (RFC 3986: letters, digits, +, -, . before the first ':', which
// comes before any '/'), absolute (/x, //host), a fragment or empty: not a file of the folder.
bool is_relative_file_reference(std::string_view ref) {
  if (ref.empty() || ref.front() == '#' || ref.front() == '/') return false;
  const std::size_t colon = ref.find(':');
  return colon == std::string_view::npos || ref.find('/') < colon;
}

bool is_attribute_start(std::string_view html, std::size_t at) {
  return at == 0 || html[at - 1] == ' ' || html[at - 1] == '\n' || html[at - 1] == '\t';
}

}  // namespace

// [impl->dsn~report-html~1]
std::vector<std::string> relative_file_references(std::string_view html) {
  std::vector<std::pair<std::size_t, std::string>> found;  // position, value
  for (std::string_view attribute : {std::string_view("href=\""), std::string_view("src=\"")}) {
    for (std::size_t at = html.find(attribute); at != std::string_view::npos; at = html.find(attribute, at + 1)) {
      if (!is_attribute_start(html, at)) continue;
      const std::size_t begin = at + attribute.size();
      const std::size_t end = html.find('"', begin);
      if (end == std::string_view::npos) break;
      std::string value = html_unescape(html.substr(begin, end - begin));
      // A query or fragment after the file name is not part of the file's name.
      value = value.substr(0, value.find_first_of("?#"));
      if (is_relative_file_reference(html.substr(begin, end - begin))) found.emplace_back(at, value);
    }
  }
  std::sort(found.begin(), found.end());
  std::vector<std::string> refs;
  for (auto& [at, value] : found) {
    if (std::find(refs.begin(), refs.end(), value) == refs.end()) refs.push_back(std::move(value));
  }
  return refs;
}

}  // namespace andi
