// SPDX-License-Identifier: BSD-3-Clause
#include "cli.hpp"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <iostream>
#include <sstream>

#include <unistd.h>

namespace cli {

Args parse_args(const Command& command, int argc, char** argv, int first) {
  Args args;
  auto takes_value = [&](const std::string& n) {
    return std::find(command.value_options.begin(), command.value_options.end(), n) != command.value_options.end();
  };
  auto is_flag = [&](const std::string& n) {
    return std::find(command.flag_options.begin(), command.flag_options.end(), n) != command.flag_options.end();
  };
  for (int i = first; i < argc; ++i) {
    const std::string a = argv[i];
    if (a == "--json") args.json = true;
    else if (a == "--quiet" || a == "-q") args.quiet = true;
    else if (a == "--help" || a == "-h") args.help = true;
    else if (a == "--accept-cell-type-10") args.accept_cell_type_10 = true;
    else if (a.size() > 2 && a.compare(0, 2, "--") == 0) {
      const std::string name = a.substr(2);
      if (takes_value(name)) {
        if (i + 1 >= argc) throw UsageError{a + " needs a value"};
        args.options[name] = argv[++i];
      } else if (is_flag(name)) {
        args.options[name] = "";
      } else {
        throw UsageError{"unknown option " + a};
      }
    } else {
      args.positional.push_back(a);
    }
  }
  return args;
}

int32_t threads_option(const Args& args) {
  if (!args.has("threads")) return 0;
  const std::string v = args.get("threads");
  char* end = nullptr;
  const long n = std::strtol(v.c_str(), &end, 10);
  if (v.empty() || *end != '\0' || n < 0 || n > 4096)
    throw UsageError{"--threads needs a number in 0..4096 (0 = all cores), got '" + v + "'"};
  return static_cast<int32_t>(n);
}

double number_option(const Args& args, const std::string& name, double fallback) {
  if (!args.has(name)) return fallback;
  const std::string text = args.get(name);
  char* end = nullptr;
  const double v = std::strtod(text.c_str(), &end);
  if (text.empty() || *end != '\0' || !std::isfinite(v)) throw UsageError{"--" + name + " needs a number, not '" + text + "'"};
  return v;
}

int report_failure(hxs_status status, const std::string& context) {
  std::cerr << "hexstruct: " << context << ": " << hxs_last_error() << " (" << hxs_status_string(status) << ")\n";
  switch (status) {
    case HXS_ERROR_FORMAT:
    case HXS_ERROR_IO:
    case HXS_ERROR_INVALID_MESH:
    case HXS_ERROR_OUT_OF_RANGE:
    case HXS_ERROR_UNSUPPORTED:
      return kBadInput;
    default:
      return kFailure;
  }
}

void check(hxs_status status, const std::string& context) {
  if (status != HXS_OK) throw StatusFailure{status, context};
}

hxs_mesh_t* read_mesh_or_throw(const std::string& path, const Args& args) {
  hxs_read_options options;
  hxs_read_options_init(&options);
  options.accept_hex_as_cell_type_10 = args.accept_cell_type_10 ? 1 : 0;
  hxs_mesh_t* mesh = nullptr;
  check(hxs_mesh_read(path.c_str(), &options, &mesh), "reading " + path);
  return mesh;
}

int32_t progress_line(double fraction, const char* stage, void* user_data) {
  // A single self-overwriting line on a terminal; nothing when stderr is a file or pipe, so
  // logs and JSON consumers stay clean.
  const bool quiet = user_data && *static_cast<const bool*>(user_data);
  static const bool terminal = isatty(fileno(stderr)) != 0;
  if (!quiet && terminal) {
    std::fprintf(stderr, "\r\033[K%s %5.1f%%", stage, 100.0 * fraction);
    if (fraction >= 1.0) std::fprintf(stderr, "\r\033[K");
    std::fflush(stderr);
  }
  return 0;
}

std::string Json::quote(const std::string& text) {
  std::string out = "\"";
  for (unsigned char c : text) {
    switch (c) {
      case '"': out += "\\\""; break;
      case '\\': out += "\\\\"; break;
      case '\n': out += "\\n"; break;
      case '\t': out += "\\t"; break;
      case '\r': out += "\\r"; break;
      default:
        if (c < 0x20) {
          char buf[8];
          std::snprintf(buf, sizeof buf, "\\u%04x", c);
          out += buf;
        } else {
          out += static_cast<char>(c);
        }
    }
  }
  return out + "\"";
}

std::string Json::number(double value) {
  if (!std::isfinite(value)) return "null";  // JSON has no NaN/Inf
  char buf[32];
  std::snprintf(buf, sizeof buf, "%.17g", value);
  return buf;
}

void Json::key(const std::string& k) {
  if (!body_.empty()) body_ += ", ";
  body_ += quote(k) + ": ";
}

Json& Json::add(const std::string& k, int64_t value) {
  key(k);
  body_ += std::to_string(value);
  return *this;
}
Json& Json::add(const std::string& k, double value) {
  key(k);
  body_ += number(value);
  return *this;
}
Json& Json::add(const std::string& k, bool value) {
  key(k);
  body_ += value ? "true" : "false";
  return *this;
}
Json& Json::add(const std::string& k, const std::string& value) {
  key(k);
  body_ += quote(value);
  return *this;
}
Json& Json::add_raw(const std::string& k, const std::string& json) {
  key(k);
  body_ += json;
  return *this;
}
Json& Json::add_array(const std::string& k, const std::vector<int64_t>& values) {
  std::string s = "[";
  for (size_t i = 0; i < values.size(); ++i) s += (i ? ", " : "") + std::to_string(values[i]);
  return add_raw(k, s + "]");
}
Json& Json::add_array(const std::string& k, const std::vector<double>& values) {
  std::string s = "[";
  for (size_t i = 0; i < values.size(); ++i) s += (i ? ", " : "") + number(values[i]);
  return add_raw(k, s + "]");
}

}  // namespace cli
