#pragma once
// Reading and writing whole text files, with errors that name the file.
#include <filesystem>
#include <string>
#include <string_view>
#include <vector>

namespace andi {

// The whole file as bytes. Throws IoError naming the path when it cannot be read.
std::string read_text_file(const std::filesystem::path& path);

// True when the first bytes of `content` hold a NUL byte (a binary file, not text).
bool looks_binary(std::string_view content);

// Writes `content` to `path` atomically: to a temporary file beside it, then a rename, so
// that a reader never sees a partial file. Creates missing parent folders. Throws IoError.
void write_text_file_atomically(const std::filesystem::path& path, std::string_view content);

// One file of a set written together.
struct TextFile {
  std::filesystem::path path;
  std::string_view content;
};

// Writes a set of files that belong together (a golden log and its metadata) as nearly at once
// as POSIX allows, which has no rename of several files in one step: every temporary first, then
// the renames. A failure while writing any temporary, or a destination that is a folder, leaves
// every destination as it was and no temporary behind; only a rename that fails after others
// succeeded (the file system failing between two renames in one folder) leaves the set mixed,
// and the error then names the files already replaced. A set that names one file twice (under any
// spelling) is refused before anything is written. Throws IoError.
void write_text_files_atomically(const std::vector<TextFile>& files);

}  // namespace andi
