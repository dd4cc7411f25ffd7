// Every command has --help: each verb `gpipm --help` lists, and each subcommand its usage names ("gpipm VERB SUB"),
// prints a usage and exits 0 for --help and -h. The overview says what every delegated verb does.
#include <gtest/gtest.h>

#include <algorithm>
#include <filesystem>
#include <regex>
#include <set>
#include <sstream>

#include "process_helpers.hpp"

using namespace gpipm::system_tests;
using namespace std::chrono_literals;

namespace {

// The commands of the overview: "launch", "component list", ..., "learn", "sim", ...
std::vector<std::string> overview_commands(const std::string& overview) {
  std::vector<std::string> names;
  std::istringstream in(overview.substr(overview.find("commands:")));
  std::smatch m;
  for (std::string line; std::getline(in, line);)
    if (std::regex_match(line, m, std::regex(R"(  ([a-z]+(?: [a-z]+)?)\s{2,}(.*))"))) {
      names.push_back(m[1]);
      EXPECT_NE(m[2].str().front(), '(') << "gpipm --help shows a path, not what it does: " << line;
    }
  return names;
}

// The subcommands a verb's usage names: "gpipm sim render ..." -> render.
std::set<std::string> subcommands(const std::string& verb, const std::string& usage) {
  std::set<std::string> subs;
  const std::regex pattern("gpipm " + verb + " ([a-z][a-z-]*)");
  for (std::sregex_iterator it(usage.begin(), usage.end(), pattern), end; it != end; ++it) subs.insert((*it)[1]);
  return subs;
}

void expect_help(const std::vector<std::string>& words) {
  for (const std::string flag : {"--help", "-h"}) {
    std::vector<std::string> argv{gpipm_exe()};
    argv.insert(argv.end(), words.begin(), words.end());
    argv.push_back(flag);
    const CommandResult r = run_command(argv, 30s);
    std::string line;
    for (const auto& w : words) line += w + " ";
    EXPECT_EQ(r.exit_code, 0) << "gpipm " << line << flag << ":\n" << r.output;
    EXPECT_TRUE(contains(r.output, "usage")) << "gpipm " << line << flag << ":\n" << r.output;
  }
}

}  // namespace

TEST(Help, EveryVerbAndSubcommandHasHelp) {
  const CommandResult overview = run_command({gpipm_exe(), "--help"}, 30s);
  ASSERT_EQ(overview.exit_code, 0) << overview.output;
  const std::vector<std::string> commands = overview_commands(overview.output);
  for (const std::string verb : {"learn", "sim", "sort", "security", "bag"})
    EXPECT_NE(std::find(commands.begin(), commands.end(), verb), commands.end()) << overview.output;
  for (const std::string& command : commands) {
    std::vector<std::string> words;
    std::istringstream in(command);
    for (std::string w; in >> w;) words.push_back(w);
    expect_help(words);
    if (words.size() != 1) continue;
    const CommandResult usage = run_command({gpipm_exe(), command, "--help"}, 30s);
    for (const std::string& sub : subcommands(command, usage.output)) expect_help({command, sub});
  }
}

// A directory given where a command expects a file is called a directory, whichever command reads it.
TEST(BadInput, ADirectoryGivenForAFileIsNamedAsSuch) {
  const std::string dir = ::testing::TempDir() + "gpipm_dir_for_file";
  std::filesystem::create_directories(dir);
  const std::vector<std::vector<std::string>> commands = {
      {"learn", "predict", dir, dir}, {"segment", dir}, {"launch", dir}, {"bag", "info", dir},
      {"calibrate", "intrinsic", dir, "-o", dir + "/x.yaml"}, {"sort", "report", dir}};
  for (auto args : commands) {
    args.insert(args.begin(), gpipm_exe());
    const auto r = run_command(args, 30s);
    EXPECT_NE(r.exit_code, 0) << args[1] << ": " << r.output;
    EXPECT_TRUE(contains(r.output, dir) && contains(r.output, "is a directory"))
        << args[1] << " " << args[2] << ": " << r.output;
  }
  std::filesystem::remove_all(dir);
}
