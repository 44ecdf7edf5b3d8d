#include "process_setup.h"

#include <spdlog/sinks/stdout_color_sinks.h>
#include <spdlog/spdlog.h>

#include <chrono>
#include <csignal>
#include <cstdlib>
#include <iostream>

namespace shoal {

void setup_logging(const std::string& process, const std::string& level_flag) {
  std::string level = level_flag;
  if (level.empty())
    if (const char* env = std::getenv("SHOAL_LOG_LEVEL")) level = env;
  if (level.empty()) level = "info";
  const auto lvl = spdlog::level::from_str(level);
  if (lvl == spdlog::level::off && level != "off") {
    std::cerr << process << ": log level '" << level
              << "': expected trace, debug, info, warn, error or off\n";
    std::exit(2);
  }
  auto logger = spdlog::stderr_color_mt(process);
  logger->set_pattern("[%H:%M:%S.%e] [%n] [%l] %v");
  logger->set_level(lvl);
  spdlog::set_default_logger(logger);
}

int usage_exit(const CLI::App& app, const CLI::ParseError& e) {
  if (e.get_exit_code() == 0) {
    std::cout << app.help();
    return 0;
  }
  std::cerr << app.get_name() << ": " << e.what() << "\n\n" << app.help();
  return 2;
}

namespace {
volatile std::sig_atomic_t g_stop_signal = 0;
extern "C" void on_stop_signal(int) {
  g_stop_signal = 1;
}
}  // namespace

StopOnSignal::StopOnSignal(std::function<void()> stop) {
  std::signal(SIGINT, on_stop_signal);
  std::signal(SIGTERM, on_stop_signal);
  watcher_ = std::thread([this, stop = std::move(stop)] {
    while (!done_) {
      if (g_stop_signal) {
        stop();
        return;
      }
      std::this_thread::sleep_for(std::chrono::milliseconds(20));
    }
  });
}

StopOnSignal::~StopOnSignal() {
  done_ = true;
  watcher_.join();
}

}  // namespace shoal
