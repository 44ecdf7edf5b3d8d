// The sweep's DDS confirmation (sweep_confirm.h).
#include "sweep_confirm.h"

#include <unistd.h>

#include <algorithm>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <iostream>
#include <random>
#include <string>

#include "child_process.h"
#include "paths.h"

namespace fs = std::filesystem;
using nlohmann::json;

namespace shoal::sweep {
namespace {

json deterministic(json r) {
  r.erase("wall_clock");
  r.erase("meta");
  return r;
}

}  // namespace

Confirmations confirm_over_dds(const std::vector<Cell>& cells, const SweepOptions& o) {
  std::vector<std::size_t> sample;
  std::mt19937_64 rng(o.seed);
  for (Strategy st : {Strategy::lorenz, Strategy::none, Strategy::keep_right})
    for (Sector sec : {Sector::frontal, Sector::crossing, Sector::same_direction}) {
      std::vector<std::size_t> pool_cells;
      for (std::size_t i = 0; i < cells.size(); ++i)
        if (cells[i].troops == 2 && cells[i].strategy == st && cell_sector(cells[i]) == sec &&
            cells[i].status == Status::run && cells[i].error.empty())
          pool_cells.push_back(i);
      if (!pool_cells.empty()) sample.push_back(pool_cells[rng() % pool_cells.size()]);
    }
  std::size_t eligible = 0;  // cells that may be drawn: the loop below ends
  for (const Cell& c : cells)
    eligible += c.troops == 2 && c.status == Status::run && c.error.empty();
  while (sample.size() < std::min<std::size_t>(o.confirm, eligible)) {
    const std::size_t i = rng() % cells.size();
    if (cells[i].troops == 2 && cells[i].status == Status::run && cells[i].error.empty() &&
        std::find(sample.begin(), sample.end(), i) == sample.end())
      sample.push_back(i);
  }
  json confirmations = json::array();
  bool all_equal = true;
  const fs::path tmp = fs::temp_directory_path() / ("shoal-sweep-" + std::to_string(getpid()));
  fs::create_directories(tmp);
  int domain = o.domain >= 0 ? o.domain : 150 + static_cast<int>(getpid() % 40);
  for (std::size_t i : sample) {
    const Cell& c = cells[i];
    const std::string file = (tmp / (c.name + ".yaml")).string();
    std::ofstream(file) << c.yaml;
    const std::string dir = (tmp / c.name).string();
    ChildProcess p("shoal run " + c.name,
                   {executable_dir() + "/shoal", "run", file, "--domain", std::to_string(domain),
                    "--out", dir, "-q", "--loss-timeout", "20"},
                   (tmp / (c.name + ".log")).string());
    p.wait_for(1800);
    bool equal = false;
    try {
      std::ifstream f(dir + "/report.json");
      const json dds = json::parse(f);
      equal = deterministic(dds) == deterministic(c.report);
    } catch (const std::exception&) {
    }
    all_equal = all_equal && equal;
    confirmations.push_back(
        {{"cell", c.name}, {"sector", to_string(cell_sector(c))}, {"equal", equal}});
    std::cout << "  DDS confirmation " << c.name << ": " << (equal ? "equal" : "DIFFERENT") << "\n"
              << std::flush;
  }
  fs::remove_all(tmp);
  return {confirmations, all_equal};
}

}  // namespace shoal::sweep
