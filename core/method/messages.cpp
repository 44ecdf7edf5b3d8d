#include "method/messages.h"

namespace shoal {

const char* to_string(TroopMode m) {
  switch (m) {
    case TroopMode::maintenance:
      return "maintenance";
    case TroopMode::bifurcation:
      return "bifurcation";
    case TroopMode::unification:
      return "unification";
    case TroopMode::reaching:
      return "reaching";
    case TroopMode::arrived:
      return "arrived";
  }
  return "unknown";
}

const char* to_string(Maneuver m) {
  switch (m) {
    case Maneuver::none:
      return "none";
    case Maneuver::pending:
      return "pending";
    case Maneuver::split:
      return "split";
    case Maneuver::one_lobe:
      return "one_lobe";
    case Maneuver::yield:
      return "yield";
    case Maneuver::follow:
      return "follow";
    case Maneuver::keep_right:
      return "keep_right";
    case Maneuver::park:
      return "park";
  }
  return "unknown";
}

const char* to_string(PlanOption o) {
  switch (o) {
    case PlanOption::go_on:
      return "go_on";
    case PlanOption::slow_down:
      return "slow_down";
    case PlanOption::wait:
      return "wait";
    case PlanOption::make_way:
      return "make_way";
  }
  return "?";
}

}  // namespace shoal
