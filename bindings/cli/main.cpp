// SPDX-License-Identifier: BSD-3-Clause
// `hexstruct COMMAND [options] FILE...` — the command table and the top-level dispatch.
// Exit codes: 0 success, 1 failure, 2 bad usage, 3 bad input. Never a crash.
#include <cstring>
#include <iostream>
#include <new>

#include "cli.hpp"

namespace cli {
extern const Command kInfoCommand;
extern const Command kConvertCommand;
extern const Command kStructureCommand;
extern const Command kQualityCommand;
extern const Command kBlocksCommand;
extern const Command kStudyCommand;
extern const Command kOptimizeCommand;
extern const Command kRemeshCommand;
extern const Command kAlignCommand;
extern const Command kSimplifyCommand;
extern const Command kGenerateCommand;
}  // namespace cli

namespace {

const cli::Command* const kCommands[] = {
    &cli::kInfoCommand,
    &cli::kConvertCommand,
    &cli::kStructureCommand,
    &cli::kQualityCommand,
    &cli::kBlocksCommand,
    &cli::kStudyCommand,
    &cli::kOptimizeCommand,
    &cli::kRemeshCommand,
    &cli::kAlignCommand,
    &cli::kSimplifyCommand,
    &cli::kGenerateCommand,
};

void print_overview(std::ostream& out) {
  out << "hexstruct " << hxs_version_string() << " - hexahedral meshes with simple global structure\n\n"
      << "usage: hexstruct COMMAND [options] FILE...\n\ncommands:\n";
  for (const cli::Command* c : kCommands) out << "  " << c->name << std::string(12 - std::strlen(c->name), ' ') << c->summary << "\n";
  out << "\ncommon options: --json  --quiet  --help  --accept-cell-type-10 (each command's --help lists its own)\n"
      << "exit codes: 0 success, 1 failure, 2 bad usage, 3 bad input\n"
      << "'hexstruct COMMAND --help' describes one command.\n";
}

}  // namespace

int main(int argc, char** argv) {
  if (argc < 2) {
    print_overview(std::cerr);
    return cli::kUsage;
  }
  const std::string name = argv[1];
  if (name == "--help" || name == "-h" || name == "help") {
    print_overview(std::cout);
    return cli::kOk;
  }
  if (name == "--version") {
    std::cout << "hexstruct " << hxs_version_string() << "\nfeatures:" << (hxs_has_feature(HXS_FEATURE_VTU) ? " vtu" : "")
              << (hxs_has_feature(HXS_FEATURE_SURFACES) ? " surfaces" : "")
              << (hxs_has_feature(HXS_FEATURE_STUDY_EIGENVALUES) ? " study-eigenvalues" : "")
#ifdef HXS_CLI_HAVE_MPI
              << " mpi"
#endif
#ifdef HXS_CLI_HAVE_GENERATE
              << " generate"  // linked with libhexstruct_generate (AGPL-3/GPL-3)
#endif
              << "\n";
    return cli::kOk;
  }
  const cli::Command* command = nullptr;
  for (const cli::Command* c : kCommands)
    if (name == c->name) command = c;
  if (!command) {
    std::cerr << "hexstruct: unknown command '" << name << "'\n\n";
    print_overview(std::cerr);
    return cli::kUsage;
  }
  try {
    const cli::Args args = cli::parse_args(*command, argc, argv, 2);
    if (args.help) {
      std::cout << command->usage;
      return cli::kOk;
    }
    return command->run(args);
  } catch (const cli::UsageError& e) {
    std::cerr << "hexstruct " << command->name << ": " << e.message << "\n\n" << command->usage;
    return cli::kUsage;
  } catch (const cli::StatusFailure& f) {
    return cli::report_failure(f.status, f.context);
  } catch (const std::bad_alloc&) {
    std::cerr << "hexstruct: out of memory\n";
    return cli::kFailure;
  } catch (const std::exception& e) {
    std::cerr << "hexstruct: " << e.what() << "\n";
    return cli::kFailure;
  }
}
