#include "andi/core/text_file.hpp"

#include <algorithm>
#include <fstream>
#include <iterator>
#include <system_error>

#include "andi/core/error.hpp"

namespace andi {

std::string read_text_file(const std::filesystem::path& path) {
  std::ifstream in(path, std::ios::binary);
  if (!in) throw IoError("cannot read file '" + path.string() + "'");
  std::string content((std::istreambuf_iterator<char>(in)), std::istreambuf_iterator<char>());
  if (in.bad()) throw IoError("error while reading file '" + path.string() + "'");
  return content;
}

bool looks_binary(std::string_view content) {
  const std::string_view head = content.substr(0, std::min<std::size_t>(content.size(), 8192));
  return head.find('\0') != std::string_view::npos;
}

// [impl->req~core-atomic-write~1]
void write_text_file_atomically(const std::filesystem::path& path, std::string_view content) {
  std::error_code ec;
  if (path.has_parent_path()) {
    std::filesystem::create_directories(path.parent_path(), ec);
    if (ec) {
      throw IoError("cannot create folder '" + path.parent_path().string() + "': " + ec.message());
    }
  }
  std::filesystem::path temporary = path;
  temporary += ".tmp";
  {
    std::ofstream out(temporary, std::ios::binary | std::ios::trunc);
    if (!out) throw IoError("cannot write file '" + temporary.string() + "'");
    out.write(content.data(), static_cast<std::streamsize>(content.size()));
    out.flush();
    if (!out) {
      out.close();
      std::filesystem::remove(temporary, ec);  // no partial file left behind (the full disk case)
      throw IoError("error while writing file '" + temporary.string() + "'");
    }
  }
  std::filesystem::rename(temporary, path, ec);
  if (ec) {
    std::filesystem::remove(temporary);
    throw IoError("cannot rename '" + temporary.string() + "' to '" + path.string() + "': " +
                  ec.message());
  }
}

}  // namespace andi
