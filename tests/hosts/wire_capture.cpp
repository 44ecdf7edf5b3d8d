#include "wire_capture.h"

#include <csignal>
#include <filesystem>
#include <sstream>
#include <stdexcept>

#include "command.h"
#include "run_support.h"
#include "test_domain.h"

namespace fs = std::filesystem;

namespace shoal::test {
namespace {

void add_all(std::set<std::string>& to, const std::string& field) {
  std::istringstream in(field);  // several occurrences in one packet: comma-separated
  for (std::string name; std::getline(in, name, ',');)
    if (!name.empty()) to.insert(name);
}

}  // namespace

WireCapture::WireCapture(const std::vector<std::string>& prefix, const std::string& interface,
                         const std::string& file, const std::string& filter)
    : file_(file) {
  std::vector<std::string> argv = prefix;
  argv.insert(argv.end(), {"/usr/bin/tshark", "-q", "-i", interface, "-f", filter, "-w", file});
  fs::remove(file);
  tshark_ = std::make_unique<ChildProcess>("tshark", argv, file + ".log");
  // dumpcap writes the pcapng section header once the interface is open.
  const bool open = wait_for(
      [&] {
        std::error_code ec;
        return tshark_->poll() || (fs::exists(file, ec) && fs::file_size(file, ec) > 0);
      },
      std::chrono::seconds(30), std::chrono::milliseconds(20));
  if (!open || tshark_->exited()) {
    tshark_->terminate(2.0);
    throw std::runtime_error("tshark did not start capturing on " + interface + " (see " + file +
                             ".log)");
  }
}

WireCapture::~WireCapture() {
  if (tshark_ && !tshark_->exited()) stop();
}

int WireCapture::stop() {
  tshark_->signal(SIGINT);
  if (!tshark_->wait_for(20.0)) tshark_->terminate(2.0);
  return tshark_->exit_code();
}

DiscoveredNames decode_discovery(const std::string& file) {
  const CommandResult r = run_command(
      {"/usr/bin/tshark", "-r", file, "-Y",
       "rtps.param.topicName or rtps.param.typeName or rtps.param.partition", "-T", "fields", "-e",
       "rtps.param.topicName", "-e", "rtps.param.typeName", "-e", "rtps.param.partition"},
      file + ".decode.log");
  DiscoveredNames names;
  if (r.exit_code != 0) {
    names.error = "tshark -r " + file + " exited with " + std::to_string(r.exit_code) + ": " +
                  read_file(file + ".decode.log");
    return names;
  }
  std::istringstream lines(r.output);
  for (std::string line; std::getline(lines, line);) {
    std::istringstream fields(line);
    std::string topic, type, partition;
    if (!std::getline(fields, topic, '\t')) continue;
    std::getline(fields, type, '\t');
    std::getline(fields, partition, '\t');
    add_all(names.topics, topic);
    add_all(names.types, type);
    add_all(names.partitions, partition);
    ++names.packets;
  }
  return names;
}

}  // namespace shoal::test
