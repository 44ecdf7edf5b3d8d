#pragma once
// Where Shoal's programs find the data files it ships (Fast DDS profiles,
// built-in scenarios): relative to their own executable, so an installed tree
// can be moved anywhere, or where the environment says. Never a path compiled
// in: a program built in one tree must not read another tree's files.
#include <stdexcept>
#include <string>
#include <vector>

namespace shoal {

/// A data file Shoal ships is in none of the places it looks.
class DataFileMissing : public std::runtime_error {
 public:
  using std::runtime_error::runtime_error;
};

/// The folder of one kind of data ("profiles" or "scenarios"), and why there:
///   $SHOAL_SCENARIOS (scenarios only), else
///   $SHOAL_DATA_DIR/<kind>, else
///   <folder of the executable>/../share/shoal/<kind>
/// (the installed layout; the build tree has the same one, build/bin beside
/// build/share/shoal). A variable set wins alone: a wrong one is reported, not
/// silently passed over for the executable's.
struct DataDir {
  std::string path;
  std::string source;  ///< "$SHOAL_DATA_DIR", "beside /opt/x/bin/shoal" ...
};
DataDir data_dir(const std::string& kind);

/// The path of `name` in data_dir(kind); throws DataFileMissing saying which
/// path was tried, why that one, and which variable to set.
std::string data_file(const std::string& kind, const std::string& name);

}  // namespace shoal
