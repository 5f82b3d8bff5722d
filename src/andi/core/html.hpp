#pragma once
// Writing HTML by hand: escaped text, and the references of a page (dsn~report-html~1).
#include <string>
#include <string_view>
#include <vector>

namespace andi {

// `text` with &, <, >, " and ' replaced by their character references, so that it is shown as
// written in an element's content or a quoted attribute value.
std::string html_escape(std::string_view text);

// The values of every href="..." and src="..." attribute of `html` (double-quoted, as
// html_escape writes them; character references decoded) that are relative references to a
// file: not a fragment (#id), not with a scheme (https:, data:, file:), not absolute (/x, //host).
// In order of appearance, each once.
std::vector<std::string> relative_file_references(std::string_view html);

}  // namespace andi
