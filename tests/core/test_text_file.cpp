#include <catch2/catch.hpp>

#include <filesystem>
#include <string>
#include <vector>

#include "andi/core/error.hpp"
#include "andi/core/text_file.hpp"

namespace fs = std::filesystem;

namespace {

// An empty folder of the given name under the system's temporary folder, made afresh.
fs::path fresh_text_file_dir(const std::string& name) {
  const fs::path dir = fs::temp_directory_path() / name;
  fs::remove_all(dir);
  fs::create_directories(dir);
  return dir;
}

}  // namespace

// [utest->req~core-atomic-write~1]
TEST_CASE("atomic writes create folders, replace content and leave no temporary file", "[core][io]") {
  const fs::path dir = fs::temp_directory_path() / "andi-test-text-file";
  fs::remove_all(dir);
  const fs::path file = dir / "a" / "b.txt";
  andi::write_text_file_atomically(file, "first\n");
  CHECK(andi::read_text_file(file) == "first\n");
  andi::write_text_file_atomically(file, std::string("second\0with NUL", 15));
  CHECK(andi::read_text_file(file) == std::string("second\0with NUL", 15));
  CHECK_FALSE(fs::exists(dir / "a" / "b.txt.tmp"));
  fs::remove_all(dir);
}

// [utest->req~core-atomic-write~1]
TEST_CASE("unreadable and unwritable paths raise IoError naming the path", "[core][io]") {
  CHECK_THROWS_AS(andi::read_text_file("/nonexistent/andi/file.txt"), andi::IoError);
  CHECK_THROWS_WITH(andi::read_text_file("/nonexistent/andi/file.txt"), Catch::Contains("/nonexistent/andi/file.txt"));
  const fs::path blocker = fs::temp_directory_path() / "andi-test-blocker";
  andi::write_text_file_atomically(blocker, "a file, not a folder");
  CHECK_THROWS_AS(andi::write_text_file_atomically(blocker / "x.txt", "y"), andi::IoError);
  fs::remove(blocker);
}

TEST_CASE("binary content is told from text by a NUL byte", "[core][io]") {
  CHECK_FALSE(andi::looks_binary("plain text\n"));
  CHECK(andi::looks_binary(std::string("a\0b", 3)));
}

// [utest->req~core-atomic-write~1]
TEST_CASE("a write that fails part way (a full disk) leaves neither the file nor its temporary",
          "[core][io][robustness]") {
  // The temporary file is a link to /dev/full, where every write fails with ENOSPC.
  const fs::path dir = fresh_text_file_dir("andi-test-full-disk");
  const fs::path file = dir / "log.csv";
  fs::create_symlink("/dev/full", dir / "log.csv.tmp");
  CHECK_THROWS_AS(andi::write_text_file_atomically(file, std::string(1 << 16, 'x')), andi::IoError);
  CHECK_FALSE(fs::exists(file));
  CHECK_FALSE(fs::is_symlink(dir / "log.csv.tmp"));
  fs::remove_all(dir);
}

// A set of files written together (andi golden bless: the log and its metadata): a failure while
// writing any temporary, or a folder in a destination's place, leaves every destination as it was.
// [utest->req~core-atomic-write~1]
TEST_CASE("a set of files is written all or nothing when a temporary or a destination fails",
          "[core][io][robustness]") {
  const fs::path dir = fresh_text_file_dir("andi-test-file-set");
  const fs::path log = dir / "case.approved.csv", meta = dir / "case.json";
  andi::write_text_files_atomically({{log, "old log\n"}, {meta, "old meta\n"}});
  CHECK(andi::read_text_file(log) == "old log\n");
  CHECK(andi::read_text_file(meta) == "old meta\n");

  // The second temporary cannot be written (a full disk): neither file changes, no temporary stays.
  fs::create_symlink("/dev/full", dir / "case.json.tmp");
  CHECK_THROWS_AS(
      andi::write_text_files_atomically({{log, std::string(1 << 16, 'x')}, {meta, std::string(1 << 16, 'y')}}),
      andi::IoError);
  CHECK(andi::read_text_file(log) == "old log\n");
  CHECK(andi::read_text_file(meta) == "old meta\n");
  CHECK_FALSE(fs::exists(dir / "case.approved.csv.tmp"));
  CHECK_FALSE(fs::is_symlink(dir / "case.json.tmp"));

  // The second destination is a folder: refused before the first is replaced.
  const fs::path blocked = dir / "blocked.json";
  fs::create_directories(blocked);
  CHECK_THROWS_WITH(andi::write_text_files_atomically({{log, "new log\n"}, {blocked, "new meta\n"}}),
                    Catch::Contains("blocked.json': Is a directory"));
  CHECK(andi::read_text_file(log) == "old log\n");
  CHECK_FALSE(fs::exists(dir / "case.approved.csv.tmp"));
  CHECK_FALSE(fs::exists(dir / "blocked.json.tmp"));

  andi::write_text_files_atomically({{log, "new log\n"}, {meta, "new meta\n"}});
  CHECK(andi::read_text_file(log) == "new log\n");
  CHECK(andi::read_text_file(meta) == "new meta\n");
  fs::remove_all(dir);
}

// read_text_file has no spec item of its own; like the test above it is tagged with the item of
// the module's writes, whose tests read back through it.
// [utest->req~core-atomic-write~1]
TEST_CASE(
    "reading a folder, a missing file or a file that fails on read raises IoError naming the path and the "
    "cause",
    "[core][io]") {
  const fs::path dir = fresh_text_file_dir("andi-test-read-folder");
  CHECK_THROWS_AS(andi::read_text_file(dir), andi::IoError);
  CHECK_THROWS_WITH(andi::read_text_file(dir), Catch::Contains("andi-test-read-folder': it is a folder"));
  CHECK_THROWS_WITH(andi::read_text_file(dir / "missing.txt"),
                    Catch::Equals("cannot read file '" + (dir / "missing.txt").string() + "'"));
  fs::remove_all(dir);
  // /proc/self/mem opens, and its first read (at address 0, never mapped) fails with EIO: the
  // library's underflow exception is turned into an IoError that names the file.
  CHECK_THROWS_AS(andi::read_text_file("/proc/self/mem"), andi::IoError);
  CHECK_THROWS_WITH(
      andi::read_text_file("/proc/self/mem"),
      Catch::StartsWith("error while reading file '/proc/self/mem': ") && Catch::Contains("Input/output error"));
}

// [utest->req~core-atomic-write~1]
TEST_CASE(
    "a temporary that cannot be opened (a folder in its place) raises IoError naming it and leaves the "
    "destination as it was",
    "[core][io][robustness]") {
  const fs::path dir = fs::temp_directory_path() / "andi-test-tmp-folder";
  fs::remove_all(dir);
  const fs::path file = dir / "out.txt";
  andi::write_text_file_atomically(file, "old\n");
  // A folder that is not empty, in the temporary's place: the clean-up after the failure removes
  // only what the write made, a regular file.
  fs::create_directories(dir / "out.txt.tmp");
  andi::write_text_file_atomically(dir / "out.txt.tmp" / "keep.txt", "kept\n");
  CHECK_THROWS_AS(andi::write_text_file_atomically(file, "new\n"), andi::IoError);
  CHECK_THROWS_WITH(andi::write_text_file_atomically(file, "new\n"),
                    Catch::Equals("cannot write file '" + (dir / "out.txt.tmp").string() + "'"));
  CHECK(andi::read_text_file(file) == "old\n");
  CHECK(andi::read_text_file(dir / "out.txt.tmp" / "keep.txt") == "kept\n");
  // An empty folder in the temporary's place is not the write's either: it stays too.
  fs::remove_all(dir / "out.txt.tmp");
  fs::create_directories(dir / "out.txt.tmp");
  CHECK_THROWS_AS(andi::write_text_file_atomically(file, "new\n"), andi::IoError);
  CHECK(fs::is_directory(dir / "out.txt.tmp"));
  CHECK(andi::read_text_file(file) == "old\n");
  fs::remove_all(dir);
}

// [utest->req~core-atomic-write~1]
TEST_CASE("a set that names one file twice is refused before anything is written", "[core][io][robustness]") {
  const fs::path dir = fresh_text_file_dir("andi-test-file-twice");
  andi::write_text_file_atomically(dir / "a.txt", "old\n");
  // The same file under two spellings: the second write would replace the first's temporary and
  // its rename would then fail after the first had replaced the file.
  const std::vector<andi::TextFile> twice{{dir / "a.txt", "one\n"}, {dir / "." / "a.txt", "two\n"}};
  CHECK_THROWS_AS(andi::write_text_files_atomically(twice), andi::IoError);
  CHECK_THROWS_WITH(andi::write_text_files_atomically(twice),
                    Catch::Contains("names '" + (dir / "." / "a.txt").string() + "' twice"));
  CHECK(andi::read_text_file(dir / "a.txt") == "old\n");
  CHECK_FALSE(fs::exists(dir / "a.txt.tmp"));
  fs::remove_all(dir);
}
