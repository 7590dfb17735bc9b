"""Validation cases from Python: the rows of `gsph validate --json`."""
import json

import pytest

import gsph
from helpers import run_gsph


def member_zero(line):
    """A `gsph validate --json` line (format 2) without its ensemble fields: member 0's rows."""
    row = json.loads(line)
    for key in ("format", "members", "requested_members"):
        row.pop(key)
    for m in row["metrics"]:
        for key in ("member_values", "member_limits", "member_targets"):
            m.pop(key, None)
    return row


def test_rows_are_gsph_validate_json():
    line = run_gsph("validate", "--json", "kernel_moments").stdout.strip().splitlines()[-1]
    result = gsph.validate("kernel_moments")
    assert result == member_zero(line)
    assert result["case"] == "kernel_moments" and result["passed"] is True
    assert all({"name", "value", "limit", "passed", "source"} <= set(m) for m in result["metrics"])


def test_cases_are_listed_and_unknown_names_refused():
    cases = {c["name"]: c for c in gsph.validation_cases()}
    assert cases["kernel_moments"]["in_default_run"] and not cases["refinement_dam_break"]["in_default_run"]
    with pytest.raises(gsph.InputError) as e:
        gsph.validate("kernel_moment")
    assert str(e.value).startswith('gsph.validate: "name": expected one of kernel_moments, hydrostatic,')
    assert str(e.value).endswith(", got kernel_moment")
