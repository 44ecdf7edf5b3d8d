// The cells of `shoal sweep` (sweep_grid.h).
#include "sweep_grid.h"

#include <utility>

#include "sweep_many.h"

namespace shoal::sweep {

SweepAxes sweep_axes(const SweepOptions& o) {
  return {o.quick ? std::vector<double>{1.0} : std::vector<double>{0.5, 1.0, 2.0},
          o.quick ? 90 : 15};
}

std::vector<Cell> sweep_cells(const SweepOptions& o, const SweepAxes& axes,
                              const std::optional<std::regex>& filter) {
  std::vector<Cell> cells;
  for (Strategy st : {Strategy::lorenz, Strategy::none, Strategy::keep_right})
    for (auto [na, nb] : {std::pair{3, 4}, std::pair{6, 6}})
      for (double ratio : axes.ratios)
        for (int a = 0; a < 360; a += axes.step) {
          Cell c;
          c.angle_deg = a;
          c.ratio = ratio;
          c.n_a = na;
          c.n_b = nb;
          c.strategy = st;
          build_cell(c);
          if (filter && !std::regex_search(c.name, *filter)) continue;
          cells.push_back(std::move(c));
        }
  for (auto [st, coordinator] :
       {std::pair{Strategy::lorenz, true}, std::pair{Strategy::lorenz, false},
        std::pair{Strategy::none, false}})
    for (int n : kManyTroops)
      for (unsigned seed = 1; seed <= (o.quick ? 1u : kManySeeds); ++seed) {
        Cell c;
        c.troops = n;
        c.seed = seed;
        c.n_a = c.n_b = 0;
        c.strategy = st;
        c.coordinator = coordinator;
        c.name = many_troops_name(n, seed, st, coordinator);
        c.yaml = many_troops_yaml(n, seed, st, coordinator);
        if (filter && !std::regex_search(c.name, *filter)) continue;
        cells.push_back(std::move(c));
      }
  // Every troop at its cruise speed: the cost of giving way, not made up.
  if (o.no_catch_up)
    for (Cell& c : cells) c.yaml += "catch_up: false\n";
  return cells;
}

}  // namespace shoal::sweep
