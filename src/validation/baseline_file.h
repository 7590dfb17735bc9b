// The baseline file of `gsph validate --baseline`: the JSON lines `gsph validate --json` writes,
// one case per line with every member's values (docs/validation.md#baseline).
#pragma once
#include <map>
#include <string>
#include <vector>

#include "validation/case_ensemble.h"

namespace gsph::validation {

// The cases of a `gsph validate --json` output, by case name.
using Baseline = std::map<std::string, CaseEnsemble>;

// Reads a file written by `gsph validate --json`; InputError names the bad line. A line of the
// older format without members (format 1: one value and a noise band per metric) is refused with
// the command that regenerates the file.
Baseline read_baseline(const std::string& path);

// What a case's run has that the baseline lacks, or the other way round: one line per row that is
// missing on one side or is a check on one side and reported on the other; one line when the case
// is not in the baseline at all. Empty when the baseline covers the run.
std::vector<std::string> coverage_gaps(const CaseResult& run, const Baseline& baseline);

// The command line that regenerates the committed baseline (in the message above).
inline constexpr const char* kRegenerateBaseline = "scripts/baseline.sh";

}  // namespace gsph::validation
