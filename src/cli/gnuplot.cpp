#include "cli/gnuplot.hpp"

#include <spawn.h>
#include <sys/wait.h>
#include <unistd.h>

#include <algorithm>
#include <cstdlib>
#include <iostream>

#include "andi/core/error.hpp"
#include "andi/core/text_file.hpp"

extern char** environ;

namespace andi::cli {

namespace fs = std::filesystem;

// The first executable file named `name` in a folder of PATH (empty entries skipped).
std::optional<fs::path> find_on_path(const std::string& name) {
  const char* path = std::getenv("PATH");
  if (path == nullptr) return std::nullopt;
  const std::string folders(path);
  std::size_t begin = 0;
  while (begin <= folders.size()) {
    const std::size_t end = std::min(folders.find(':', begin), folders.size());
    if (end > begin) {
      const fs::path candidate = fs::path(folders.substr(begin, end - begin)) / name;
      if (::access(candidate.c_str(), X_OK) == 0 && !fs::is_directory(candidate)) return candidate;
    }
    begin = end + 1;
  }
  return std::nullopt;
}

// Runs `gnuplot -e "png='<png>'" <script>` and returns its exit status (-1 if it did not exit).
int run_gnuplot(const fs::path& gnuplot, const fs::path& script, const fs::path& png) {
  std::string quoted_png = "png='";
  for (char c : png.string()) quoted_png += c == '\'' ? std::string("''") : std::string(1, c);
  quoted_png += "'";
  std::string program = gnuplot.string();
  std::string dash_e = "-e";
  std::string script_path = script.string();
  char* argv[] = {program.data(), dash_e.data(), quoted_png.data(), script_path.data(), nullptr};
  pid_t pid = 0;
  if (posix_spawn(&pid, program.c_str(), nullptr, nullptr, argv, environ) != 0) return -1;
  int status = 0;
  if (waitpid(pid, &status, 0) != pid || !WIFEXITED(status)) return -1;
  return WEXITSTATUS(status);
}

std::optional<fs::path> gnuplot_or_explain(const std::string& command) {
  std::optional<fs::path> gnuplot = find_on_path("gnuplot");
  if (!gnuplot) {
    std::cerr << command
              << ": gnuplot not found on PATH; install the Debian package gnuplot-nox\n"
                 "(apt-get install gnuplot-nox). Nothing was written.\n";
  }
  return gnuplot;
}

// [impl->req~cli-plot~1]
void draw_figures(const fs::path& gnuplot, const std::vector<const sim::Figure*>& figures,
                  const std::map<std::string, std::string>& csv_path_by_label, const fs::path& out_dir,
                  const std::function<void(const sim::Figure&, const fs::path&, const fs::path&)>& on_figure) {
  for (const sim::Figure* f : figures) {
    const fs::path png = out_dir / (f->id + ".png");
    const fs::path script = out_dir / (f->id + ".gp");
    write_text_file_atomically(script, sim::gnuplot_script(*f, csv_path_by_label, png.string()));
    // gnuplot draws into a temporary file renamed into place on success (req~core-atomic-write~1).
    fs::path partial = png;
    partial += ".partial";
    const int status = run_gnuplot(gnuplot, script, partial);
    if (status != 0 || !fs::exists(partial)) {
      fs::remove(partial);
      throw Error("gnuplot failed on " + script.string() + " (exit status " + std::to_string(status) + ")");
    }
    fs::rename(partial, png);
    if (on_figure) on_figure(*f, png, script);
  }
}

}  // namespace andi::cli
