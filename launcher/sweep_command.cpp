// `shoal sweep` (sweep_command.h): the cells listed, run over a pool of
// threads, confirmed over DDS and tabled.
#include "sweep_command.h"

#include <algorithm>
#include <atomic>
#include <chrono>
#include <filesystem>
#include <fstream>
#include <iostream>
#include <map>
#include <mutex>
#include <optional>
#include <regex>
#include <thread>
#include <vector>

#include "sweep_cell.h"
#include "sweep_confirm.h"
#include "sweep_cost.h"
#include "sweep_grid.h"
#include "sweep_many.h"
#include "sweep_tables.h"
#include "text/number_text.h"

namespace fs = std::filesystem;

namespace shoal {

using namespace sweep;

namespace {

// Runs task(i) for every i below n over `jobs` threads, and waits for them.
template <class Task>
void on_pool(unsigned jobs, std::size_t n, const Task& task) {
  std::atomic<std::size_t> next{0};
  std::vector<std::thread> pool;
  pool.reserve(jobs);
  for (unsigned j = 0; j < jobs; ++j)
    pool.emplace_back([&] {
      for (std::size_t i; (i = next++) < n;) task(i);
    });
  for (auto& t : pool) t.join();
}

// The many-troop cells' troops alone, once per seed, troop count and strategy
// (the coordinator has nothing to do for one troop): run on the same threads
// as the cells, all before them, since a cell's troop costs take its troops'
// solo reports. Then the cells, with a line every 24 of them.
void run_cells(std::vector<Cell>& cells, std::map<SoloKey, Solo>& solos,
               const std::vector<Solo*>& solo_list, unsigned jobs) {
  std::atomic<std::size_t> done{0};
  std::mutex print;
  on_pool(jobs, solo_list.size(), [&](std::size_t i) { run_solo(*solo_list[i]); });
  on_pool(jobs, cells.size(), [&](std::size_t i) {
    Cell& c = cells[i];
    run_cell(c, c.troops == 2 ? nullptr : &solos.at(solo_key(c)).runs);
    const std::size_t n = ++done;
    if (n % 24 == 0 || n == cells.size()) {
      std::lock_guard lk(print);
      std::cout << "  " << n << "/" << cells.size() << " cells\n" << std::flush;
    }
  });
  for (Cell& c : cells)
    if (c.troops != 2) {
      const Solo& solo = solos.at(solo_key(c));
      c.longest_solo = solo.longest;
      c.solo_error = solo.error;
    }
}

// --only: a line per cell and the tables of the cells run, printed, not
// written. 0 when every cell that ran succeeded.
int print_selected(const std::vector<Cell>& cells, double seconds, const SweepAxes& axes) {
  bool all_ok = true;
  for (const Cell& c : cells) {
    print_cell(std::cout, c);
    all_ok = all_ok && (c.status != Status::run || (c.error.empty() && c.success));
  }
  std::cout << cells.size() << " cell(s) in " << text::fixed(seconds, 1) << " s\n";
  nlohmann::json costs;
  for (Strategy st : {Strategy::lorenz, Strategy::none, Strategy::keep_right})
    costs[to_string(st)]["non_priority"] = non_priority_rows(cells, st, axes.ratios);
  std::cout << non_priority_markdown(costs) << many_troops_markdown(many_results(cells));
  return all_ok ? 0 : 1;  // 1: some cell that ran failed or could not run
}

}  // namespace

int run_sweep(const SweepOptions& o) {
  std::optional<std::regex> filter;
  if (!o.only.empty()) {
    try {
      filter.emplace(o.only);
    } catch (const std::regex_error& e) {
      std::cerr << "shoal sweep: --only '" << o.only << "': not a valid regular expression ("
                << e.what() << ")\n";
      return 2;
    }
  }
  const SweepAxes axes = sweep_axes(o);
  std::vector<Cell> cells = sweep_cells(o, axes, filter);
  if (cells.empty()) {
    std::cerr << "shoal sweep: --only '" << o.only << "' matches no cell (names look like "
              << "sweep-a90-r2.0-6x6-lorenz)\n";
    return 2;
  }
  // The sample is drawn from the two-troop cells: asking for more could never end.
  const auto pairs = static_cast<std::size_t>(
      std::count_if(cells.begin(), cells.end(), [](const Cell& c) { return c.troops == 2; }));
  if (!filter && o.confirm > pairs) {
    std::cerr << "shoal sweep: --confirm " << o.confirm << ": expected at most " << pairs
              << ", the two-troop cells this sweep runs\n";
    return 2;
  }
  if (!o.scenarios.empty()) {
    fs::create_directories(o.scenarios);
    for (const Cell& c : cells) std::ofstream(fs::path(o.scenarios) / (c.name + ".yaml")) << c.yaml;
  }
  std::map<SoloKey, Solo> solos;
  for (const Cell& c : cells)
    if (c.troops != 2) solos.try_emplace(solo_key(c), Solo{c.name, c.yaml, std::nullopt, {}, {}});
  std::vector<Solo*> solo_list;
  solo_list.reserve(solos.size());
  for (auto& [key, solo] : solos) solo_list.push_back(&solo);

  const unsigned jobs = o.jobs ? o.jobs : std::max(1u, std::thread::hardware_concurrency());
  std::cout << "shoal sweep: " << cells.size() << " cells";
  if (!solo_list.empty()) std::cout << " and " << solo_list.size() << " solo scenarios";
  std::cout << " on " << jobs << " thread(s)\n" << std::flush;
  const auto t0 = std::chrono::steady_clock::now();
  run_cells(cells, solos, solo_list, jobs);
  const double seconds =
      std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
  if (filter) return print_selected(cells, seconds, axes);
  const Confirmations confirmed = confirm_over_dds(cells, o);
  write_tables(cells, confirmed.table,
               SweepRun{seconds, jobs, solo_list.size(), axes.ratios, axes.step}, o);
  return confirmed.all_equal ? 0 : 1;
}

}  // namespace shoal
