#include "node_main.h"

#include <spdlog/spdlog.h>

#include "scenario/scenario_loader.h"
#include "scenario_wait.h"

namespace shoal {

int node_failure_exit(const std::exception_ptr& e) {
  try {
    std::rethrow_exception(e);
  } catch (const UserError& x) {
    spdlog::error("{}", x.what());
    return 2;
  } catch (const SeveralRuns& x) {
    spdlog::error("{}", x.what());
    return 2;
  } catch (const ScenarioInvalid& x) {
    spdlog::error("the simulator's scenario is invalid here:\n{}", x.what());
    return 2;
  } catch (const std::exception& x) {
    spdlog::error("{}", x.what());
    return 1;
  }
}

}  // namespace shoal
