// amtcal-calib compare --config FILE --out DIR: the multi-objective algorithms side by side.
#include <fmt/core.h>

#include <cstdio>
#include <memory>

#include "amtcal/calib/formats/config.hpp"
#include "amtcal/calib/formats/input_file.hpp"
#include "amtcal/calib/jobs/compare_job.hpp"
#include "commands.hpp"

namespace amtcal::calib::app {
namespace {

struct CompareOptions {
  std::string config_path;
  std::string out_dir;
};

int run_compare_command(const CompareOptions& o) {
  const std::string text = read_input_file(o.config_path);
  ConfigFile config = ConfigFile::parse(text, o.config_path);
  const jobs::CompareSettings settings = jobs::read_compare_settings(config);
  const jobs::CompareOutcome outcome = jobs::run_compare(settings, [](const std::string& line) {
    fmt::print("compare: {}\n", line);
    std::fflush(stdout);  // progress shows in a log file as it happens
  });
  jobs::write_compare_outputs(o.out_dir, outcome, text);
  fmt::print("{}\ncompare: wrote {}/compare.csv, summary.txt, config.toml\n", outcome.summary, o.out_dir);
  return 0;
}

}  // namespace

Command add_compare_command(CLI::App& parent) {
  auto o = std::make_shared<CompareOptions>();
  CLI::App* cmd = parent.add_subcommand(
      "compare", "Run NSGA-II, SPEA2, NNIA, MLIA, MLIA (GP-HM) with equal settings and seeds; write compare.csv");
  add_job_options(*cmd, o->config_path, "TOML job file ([compare] table, docs/MOO.md)", o->out_dir,
                  "output directory (created; files replaced atomically)");
  return {cmd, [o] { return run_compare_command(*o); }};
}

}  // namespace amtcal::calib::app
