#include "exit_record.h"

#include <fstream>
#include <nlohmann/json.hpp>

namespace shoal {

void write_exit_record(const std::string& dir, const std::vector<ProcessExit>& exits) {
  nlohmann::json list = nlohmann::json::array();
  for (const ProcessExit& e : exits)
    list.push_back({{"role", e.role},
                    {"label", e.label},
                    {"pid", e.pid},
                    {"exit_code", e.exit_code},
                    {"signal", e.by_signal ? nlohmann::json(e.exit_code - 128) : nullptr},
                    {"stopped_by_launcher", e.stopped_by_launcher}});
  std::ofstream(dir + "/exits.json") << nlohmann::json{{"processes", list}}.dump(2) << "\n";
}

}  // namespace shoal
