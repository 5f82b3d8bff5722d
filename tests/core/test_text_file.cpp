#include <catch2/catch.hpp>

#include <filesystem>
#include <string>

#include "andi/core/error.hpp"
#include "andi/core/text_file.hpp"

namespace fs = std::filesystem;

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
TEST_CASE("a write that fails part way (a full disk) leaves neither the file nor its temporary", "[core][io][robustness]") {
  // The temporary file is a link to /dev/full, where every write fails with ENOSPC.
  const fs::path dir = fs::temp_directory_path() / "andi-test-full-disk";
  fs::remove_all(dir);
  fs::create_directories(dir);
  const fs::path file = dir / "log.csv";
  fs::create_symlink("/dev/full", dir / "log.csv.tmp");
  CHECK_THROWS_AS(andi::write_text_file_atomically(file, std::string(1 << 16, 'x')), andi::IoError);
  CHECK_FALSE(fs::exists(file));
  CHECK_FALSE(fs::is_symlink(dir / "log.csv.tmp"));
  fs::remove_all(dir);
}
