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

}  // namespace shoal
