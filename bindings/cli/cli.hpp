// SPDX-License-Identifier: BSD-3-Clause
// The `hexstruct` command's shared pieces: argument parsing, exit codes, JSON output,
// status reporting and a progress line. Commands use only hexstruct.h.
#pragma once
#include <cstdint>
#include <map>
#include <string>
#include <vector>

#include "hexstruct/hexstruct.h"

namespace cli {

enum ExitCode : int { kOk = 0, kFailure = 1, kUsage = 2, kBadInput = 3 };

/// Parsed command line: common flags, command options and positionals.
struct Args {
  bool json = false;
  bool quiet = false;
  bool help = false;
  bool accept_cell_type_10 = false;  // read 8-node cells stored under VTK type 10 as hexes
  std::vector<std::string> positional;
  std::map<std::string, std::string> options;  // --name value  or  --name (value "")
  bool has(const std::string& name) const { return options.count(name) != 0; }
  std::string get(const std::string& name, const std::string& fallback = "") const {
    auto it = options.find(name);
    return it == options.end() ? fallback : it->second;
  }
};

/// A command: its usage text, its own option table (the options that take a value, the flags;
/// --json, --quiet, --help and --accept-cell-type-10 are accepted by every command, since every
/// command reads a mesh and prints), and its body.
struct Command {
  const char* name;
  const char* summary;
  const char* usage;  // printed by --help
  std::vector<std::string> value_options;
  std::vector<std::string> flag_options;
  int (*run)(const Args& args);
};

/// Thrown for bad usage; main prints it with the command's usage and exits with kUsage.
struct UsageError {
  std::string message;
};

Args parse_args(const Command& command, int argc, char** argv, int first);

/// The value of --threads for commands whose table has it: 0..4096, 0 (also when absent) = all
/// cores, as hxs_quality_options.threads. Throws UsageError otherwise.
int32_t threads_option(const Args& args);

/// The value of --name as a number, `fallback` when absent; throws UsageError when it is not one.
double number_option(const Args& args, const std::string& name, double fallback);

/// Maps a failed status to an exit code (bad input → 3, else 1) and prints the message.
int report_failure(hxs_status status, const std::string& context);
/// Throws StatusFailure carrying the status if it is not HXS_OK.
void check(hxs_status status, const std::string& context);
struct StatusFailure {
  hxs_status status;
  std::string context;
};

/// Owns a mesh handle for the command's lifetime.
class MeshHandle {
 public:
  explicit MeshHandle(hxs_mesh_t* mesh = nullptr) : mesh_(mesh) {}
  MeshHandle(const MeshHandle&) = delete;
  MeshHandle& operator=(const MeshHandle&) = delete;
  ~MeshHandle() { hxs_mesh_destroy(mesh_); }
  const hxs_mesh_t* get() const { return mesh_; }
  /// Takes `mesh` (a derived mesh, e.g. with sets added), destroying the one held.
  void reset(hxs_mesh_t* mesh) {
    hxs_mesh_destroy(mesh_);
    mesh_ = mesh;
  }

 private:
  hxs_mesh_t* mesh_;
};

/// Reads a mesh (honouring --accept-cell-type-10) or throws StatusFailure.
hxs_mesh_t* read_mesh_or_throw(const std::string& path, const Args& args);

/// Progress on stderr (a single updating line), unless quiet.
int32_t progress_line(double fraction, const char* stage, void* user_data);

/// A minimal ordered JSON object writer.
class Json {
 public:
  Json& add(const std::string& key, int64_t value);
  Json& add(const std::string& key, int32_t value) { return add(key, static_cast<int64_t>(value)); }
  Json& add(const std::string& key, double value);
  Json& add(const std::string& key, bool value);
  Json& add(const std::string& key, const std::string& value);
  Json& add(const std::string& key, const char* value) { return add(key, std::string(value)); }
  Json& add_raw(const std::string& key, const std::string& json);  // value already JSON
  Json& add_array(const std::string& key, const std::vector<int64_t>& values);
  Json& add_array(const std::string& key, const std::vector<double>& values);
  std::string str() const { return "{" + body_ + "}"; }
  static std::string quote(const std::string& text);
  static std::string number(double value);

 private:
  void key(const std::string& k);
  std::string body_;
};

}  // namespace cli
