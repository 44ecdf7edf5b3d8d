#include "installed_tree.h"

#include <sys/wait.h>
#include <unistd.h>

#include <algorithm>
#include <array>
#include <atomic>
#include <cstdio>
#include <filesystem>

namespace fs = std::filesystem;

namespace shoal::test {

std::string install_into(const std::string& prefix) {
  const std::string cmd = std::string("'") + SHOAL_CMAKE + "' --install '" + SHOAL_BUILD_DIR +
                          "' --prefix '" + prefix + "' 2>&1";
  std::string out;
  FILE* p = ::popen(cmd.c_str(), "r");
  std::array<char, 4096> buf;
  std::size_t n;
  while (p && (n = std::fread(buf.data(), 1, buf.size(), p)) > 0) out.append(buf.data(), n);
  const int st = p ? ::pclose(p) : -1;
  if (WIFEXITED(st) && WEXITSTATUS(st) == 0) return "";
  return cmd + " failed:\n" + out;
}

std::string scratch_dir(const std::string& tag) {
  static std::atomic<int> counter = 0;
  const fs::path d = fs::temp_directory_path() / ("shoal-install-" + std::to_string(::getpid()) +
                                                  "-" + tag + "-" + std::to_string(counter++));
  fs::remove_all(d);
  fs::create_directories(d);
  return d.string();
}

std::vector<std::string> file_names(const std::string& dir) {
  std::vector<std::string> names;
  std::error_code ec;
  for (const auto& e : fs::directory_iterator(dir, ec))
    if (!e.is_directory()) names.push_back(e.path().filename().string());
  std::sort(names.begin(), names.end());
  return names;
}

}  // namespace shoal::test
