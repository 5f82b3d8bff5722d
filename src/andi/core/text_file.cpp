#include "andi/core/text_file.hpp"

#include <algorithm>
#include <fstream>
#include <iterator>
#include <system_error>

#include "andi/core/error.hpp"

namespace andi {

std::string read_text_file(const std::filesystem::path& path) {
  // A folder opens as a stream on Linux and fails on the first read with the library's
  // "basic_filebuf::underflow" and no name (issue 20): named here.
  std::error_code ec;
  if (std::filesystem::is_directory(path, ec))
    throw IoError("cannot read file '" + path.string() + "': it is a folder");
  std::ifstream in(path, std::ios::binary);
  if (!in) throw IoError("cannot read file '" + path.string() + "'");
  std::string content;
  try {
    content.assign(std::istreambuf_iterator<char>(in), std::istreambuf_iterator<char>());
  } catch (const std::exception& e) {
    throw IoError("error while reading file '" + path.string() + "': " + e.what());
  }
  if (in.bad()) throw IoError("error while reading file '" + path.string() + "'");
  return content;
}

bool looks_binary(std::string_view content) {
  const std::string_view head = content.substr(0, std::min<std::size_t>(content.size(), 8192));
  return head.find('\0') != std::string_view::npos;
}

namespace {

std::filesystem::path temporary_of(const std::filesystem::path& path) {
  std::filesystem::path temporary = path;
  temporary += ".tmp";
  return temporary;
}

// Writes `content` to `path`'s temporary, creating missing parent folders; on failure removes
// the temporary and throws IoError.
void write_temporary(const std::filesystem::path& path, std::string_view content) {
  std::error_code ec;
  if (path.has_parent_path()) {
    std::filesystem::create_directories(path.parent_path(), ec);
    if (ec) {
      throw IoError("cannot create folder '" + path.parent_path().string() + "': " + ec.message());
    }
  }
  const std::filesystem::path temporary = temporary_of(path);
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

// Removes the temporaries the write made: regular files only, so that a folder of a temporary's
// name (the user's, even an empty one) stays.
void remove_temporaries(const std::vector<TextFile>& files) {
  std::error_code ec;
  for (const auto& f : files) {
    const std::filesystem::path temporary = temporary_of(f.path);
    if (std::filesystem::is_regular_file(std::filesystem::symlink_status(temporary, ec))) {
      std::filesystem::remove(temporary, ec);
    }
  }
}

// The same file named twice in a set (under any spelling) would have its first temporary replaced
// by the second and the second rename fail after the first: refused before anything is written.
void require_distinct(const std::vector<TextFile>& files) {
  std::vector<std::filesystem::path> seen;
  for (const auto& f : files) {
    std::error_code ec;
    std::filesystem::path p = std::filesystem::weakly_canonical(f.path, ec);
    if (ec) p = std::filesystem::absolute(f.path).lexically_normal();
    if (std::find(seen.begin(), seen.end(), p) != seen.end()) {
      throw IoError("a set of files to write names '" + f.path.string() + "' twice");
    }
    seen.push_back(p);
  }
}

}  // namespace

// [impl->req~core-atomic-write~1]
void write_text_file_atomically(const std::filesystem::path& path, std::string_view content) {
  write_text_files_atomically({{path, content}});
}

// [impl->req~core-atomic-write~1]
void write_text_files_atomically(const std::vector<TextFile>& files) {
  require_distinct(files);
  try {
    for (const auto& f : files) write_temporary(f.path, f.content);
  } catch (const IoError&) {
    remove_temporaries(files);
    throw;
  }
  // A folder in a destination's place makes its rename fail: found before any file is replaced.
  for (const auto& f : files) {
    std::error_code ec;
    if (std::filesystem::is_directory(f.path, ec)) {
      remove_temporaries(files);
      throw IoError("cannot rename '" + temporary_of(f.path).string() + "' to '" + f.path.string() +
                    "': Is a directory");
    }
  }
  std::string replaced;
  for (std::size_t i = 0; i < files.size(); ++i) {
    std::error_code ec;
    std::filesystem::rename(temporary_of(files[i].path), files[i].path, ec);
    if (ec) {
      remove_temporaries(std::vector<TextFile>(files.begin() + static_cast<std::ptrdiff_t>(i), files.end()));
      throw IoError("cannot rename '" + temporary_of(files[i].path).string() + "' to '" + files[i].path.string() +
                    "': " + ec.message() + (replaced.empty() ? "" : " (already replaced: " + replaced + ")"));
    }
    replaced += (replaced.empty() ? "" : ", ") + files[i].path.string();
  }
}

}  // namespace andi
