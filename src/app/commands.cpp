#include "app/commands.h"

#include <memory>

#include "app/run_command.h"
#include "app/render_command.h"
#include "app/fill_command.h"
#include "app/info_command.h"
#include "app/validate_command.h"

namespace gsph::app {

namespace {
struct CommandState {
  ValidateOptions validate;
  InfoOptions info;
  FillCommandOptions fill;
  RenderCommandOptions render;
  RunCommandOptions run;
};
CommandState& state() {
  static CommandState s;  // lives for the one parse of main(); not shared across threads
  return s;
}
}  // namespace

void register_commands(CLI::App& cli) {
  CommandState& s = state();
  CLI::App* run = cli.add_subcommand("run", "run a case file; writes the run directory");
  run->add_option("case", s.run.case_file, "case file (JSON)");
  run->add_option("--resume", s.run.resume_dir, "continue an interrupted run directory from its checkpoint");
  run->add_option("-o,--output", s.run.output_dir,
                  "run directory, new or empty (default: runs/<case name>)");
  run->add_flag("--overwrite", s.run.overwrite,
                "the run directory holds an earlier run: delete it first");
  run->add_option("--set", s.run.overrides, "override a case value: key.path=value (repeatable)");
  run->add_flag("--quiet", s.run.quiet, "no progress line");
  add_render_command(cli, s.render);
  add_fill_command(cli, s.fill);
  CLI::App* validate = cli.add_subcommand("validate", "run validation cases; exit 1 if any fails");
  validate->add_option("names", s.validate.names, "case names (default: all)");
  validate->add_flag("--json", s.validate.json, "one JSON object per case");
  validate->add_option("--report", s.validate.report_dir, "directory for CSV report files");
  validate->add_option("--ensemble", s.validate.ensemble,
                       "also run N members whose starts are moved by 1e-9 of the spacing (every "
                       "member's values are written; with --baseline: default the baseline's N)");
  validate->add_option("--member", s.validate.member,
                       "run only noise-ensemble member K (starts moved by 1e-9 of the spacing, seed K)");
  validate->add_option("--baseline", s.validate.baseline_file,
                       "compare both ensembles row by row with this `--json` output; exit 1 on a "
                       "REGRESSION or a FLAKY check");
  validate->add_option("--accept-dropped", s.validate.accept_dropped,
                       "with --baseline: CASE.METRIC, a check this change removes or demotes on "
                       "purpose (repeatable)");
  validate->add_flag("--list", s.validate.list,
                     "print the chosen cases (default: the default run), one per line, and exit");
  validate->add_flag("--fail-fast", s.validate.fail_fast,
                     "with --baseline: stop at the first member that fails the gate for sure");
  CLI::App* info = cli.add_subcommand("info", "summary of a 3DGS .ply or a run archive (run.h5)");
  info->add_option("file", s.info.file, ".ply or run.h5");
  info->add_flag("--case-reference", s.info.case_reference,
                 "print every case-file key with type, default, accepted values and unit");
}

int run_selected(CLI::App& cli) {
  CommandState& s = state();
  if (cli.got_subcommand("run")) return run_run(s.run);
  if (cli.got_subcommand("render")) return run_render(s.render);
  if (cli.got_subcommand("fill")) return run_fill(s.fill);
  if (cli.got_subcommand("validate")) return run_validate(s.validate);
  if (cli.got_subcommand("info")) return run_info(s.info);
  return 2;
}

}  // namespace gsph::app
