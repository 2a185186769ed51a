"""What CI systems read of a run (issue 22): `awd regress --junit` checked
against the JUnit XSD CI readers follow (fixtures/schemas/junit/junit.xsd),
and `summary.json` against its published JSON Schema
(docs/summary.schema.json), both on a short manoeuvre run by the CLI."""

from __future__ import annotations

import copy
import json
import re
import xml.etree.ElementTree as ET

import jsonschema
import pytest
import xmlschema

from conftest import REPO, SHORT_STRAIGHT, run_cli

JUNIT_XSD = REPO / "fixtures" / "schemas" / "junit" / "junit.xsd"
SUMMARY_SCHEMA = REPO / "docs" / "summary.schema.json"
#: The golden value the failing check moves.
METRIC = "-/symbolic/final_speed_mps"
#: How far it is moved [m/s]: far outside its tolerance (1e-9 + 1e-6·|v|).
SHIFT_MPS = 1.0


@pytest.fixture(scope="module")
def short_file(tmp_path_factory):
    f = tmp_path_factory.mktemp("short") / "short.toml"
    f.write_text(SHORT_STRAIGHT)
    return f


@pytest.fixture(scope="module")
def junit_schema():
    return xmlschema.XMLSchema(str(JUNIT_XSD))


def regress(short_file, golden, *extra, check=True):
    return run_cli("regress", "--manoeuvre", str(short_file), "--golden", str(golden), *extra, check=check)


def test_regress_junit_is_valid_and_its_failure_names_metric_golden_value_tolerance(
    short_file, junit_schema, tmp_path
):
    """Reference: the JUnit XML structure Apache Ant writes and Jenkins,
    GitLab and GitHub's JUnit readers follow (fixtures/schemas/junit/junit.xsd). Bug caught: a required
    attribute or element missing (hostname, timestamp, properties,
    system-out), a failure without its type, or a failure that does not
    carry the metric, golden value, current value and tolerance."""
    golden = tmp_path / "golden"
    regress(short_file, golden, "--bless")
    junit, summary = tmp_path / "junit.xml", tmp_path / "summary.md"
    regress(short_file, golden, "--junit", str(junit), "--summary", str(summary))
    junit_schema.validate(str(junit))
    root = ET.parse(junit).getroot()
    assert root.tag == "testsuites"
    cases = root.findall("./testsuite/testcase")
    assert cases and not root.findall(".//failure")
    names = {c.get("name") for c in cases}
    assert {"-/symbolic", "-/multibody", "-/symbolic_vs_multibody"} <= names, names
    assert "**PASS**" in summary.read_text()

    g = json.loads((golden / "short.json").read_text())
    value = g["metrics"][METRIC]["value"]
    g["metrics"][METRIC]["value"] = value + SHIFT_MPS
    (golden / "short.json").write_text(json.dumps(g))
    p = regress(short_file, golden, "--junit", str(junit), "--summary", str(summary), check=False)
    assert p.returncode == 3, p.stderr
    junit_schema.validate(str(junit))
    root = ET.parse(junit).getroot()
    failures = root.findall(".//failure")
    assert len(failures) == 1
    suite = root.find("testsuite")
    assert suite.get("failures") == "1" and int(suite.get("tests")) == len(cases)
    text = failures[0].text
    m = re.search(re.escape(METRIC) + r": fail; golden (\S+), value (\S+), .*abs_tol (\S+), rel_tol (\S+)\)", text)
    assert m, text
    assert float(m.group(1)) == value + SHIFT_MPS and float(m.group(2)) == value
    assert float(m.group(3)) == g["metrics"][METRIC]["abs_tol"]
    assert float(m.group(4)) == g["metrics"][METRIC]["rel_tol"]
    md = summary.read_text()
    assert "**REGRESSION**" in md and METRIC in md


def test_the_junit_schema_check_can_fail(junit_schema):
    """Reference: the XSD's required attributes. Bug caught: a schema check
    that passes anything (a wrong file, a lax validator)."""
    bad = '<testsuites><testsuite name="x" tests="1"/></testsuites>'
    assert not junit_schema.is_valid(bad)


@pytest.fixture(scope="module")
def summary_json(short_file, tmp_path_factory):
    out = tmp_path_factory.mktemp("compare") / "out"
    run_cli("compare", "--manoeuvre", str(short_file), "--out", str(out))
    return json.loads((out / "summary.json").read_text())


@pytest.fixture(scope="module")
def summary_validator():
    schema = json.loads(SUMMARY_SCHEMA.read_text())
    jsonschema.Draft202012Validator.check_schema(schema)
    return jsonschema.Draft202012Validator(schema)


def test_summary_json_follows_its_published_schema(summary_json, summary_validator):
    """Reference: docs/summary.schema.json (draft 2020-12). Bug caught: a
    field added or renamed without the schema, a comparison written as
    serde's {"result": {"Ok": ...}}, a status that is not `ok`/`failed`."""
    errors = [f"{list(e.path)}: {e.message}" for e in summary_validator.iter_errors(summary_json)]
    assert not errors, errors
    comparisons = summary_json["manoeuvres"][0]["comparisons"]
    assert comparisons and all(c["status"] == "ok" for c in comparisons)


def test_the_summary_schema_refuses_the_rust_shaped_comparison(summary_json, summary_validator):
    """Reference: the schema's tagged comparison. Bug caught: a schema too
    loose to tell `{"result": {"Ok": ...}}` (the old form) from the new, or
    a failed comparison without its reason."""
    old = copy.deepcopy(summary_json)
    c = old["manoeuvres"][0]["comparisons"][0]
    body = {k: v for k, v in c.items() if k not in ("case", "status", "slip")}
    old["manoeuvres"][0]["comparisons"][0] = {"case": c["case"], "result": {"Ok": body}, "slip": c.get("slip")}
    assert not summary_validator.is_valid(old)
    failed = copy.deepcopy(summary_json)
    failed["manoeuvres"][0]["comparisons"][0] = {"case": "-", "status": "failed", "reason": "too short", "slip": None}
    assert summary_validator.is_valid(failed)
    del failed["manoeuvres"][0]["comparisons"][0]["reason"]
    assert not summary_validator.is_valid(failed)
