#pragma once
#include <CLI/CLI.hpp>
#include <ostream>
#include <string>

#include "keys_plan.h"
#include "scenario/scenario.h"

namespace shoal {

struct KeysOptions {
  std::string scenario;  ///< path or built-in name
  std::string out;       ///< the keystore folder
  keys::Layout layout;
  bool quiet = false;
};

/// `shoal keys SCENARIO --out DIR [--robots-per-agent N] [--agent-per-troop] [--statistics]`.
CLI::App* add_keys_command(CLI::App& app, KeysOptions& o);
/// Exit code: 0 made, 2 bad input, 1 openssl failed.
int keys_command(const KeysOptions& o);

/// Makes a keystore for `s` in `dir` (created; an existing keystore there is
/// refused, a CA must not be replaced under identities it signed): the two CAs,
/// signed governance, and every identity of keys::plan_identities with its
/// signed permissions and filled secure.xml, and keystore.json listing them.
/// Throws keys::KeysError (openssl, or the folder) with what went wrong.
void make_keystore(const Scenario& s, const keys::Layout& layout, const std::string& dir,
                   std::ostream* progress);

/// Empty when keystore `dir` holds every identity in `names`; else a message
/// naming the first one missing and how to make it.
std::string keystore_lacks(const std::string& dir, const std::vector<std::string>& names);

}  // namespace shoal
