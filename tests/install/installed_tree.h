#pragma once
// A scratch installation of the build tree's Shoal, as a user makes one.
#include <string>
#include <vector>

namespace shoal::test {

/// `cmake --install <build tree> --prefix <prefix>`; empty on success, else
/// what cmake said.
std::string install_into(const std::string& prefix);

/// A fresh empty folder under the system's temporary folder (outside the
/// source and build trees), unique to this process and call.
std::string scratch_dir(const std::string& tag);

/// The names of the regular files (and links) directly in `dir`, sorted.
std::vector<std::string> file_names(const std::string& dir);

}  // namespace shoal::test
