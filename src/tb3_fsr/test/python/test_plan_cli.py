"""The `plan` CLI on bad input (issue 11, item 5): a queries path that is a directory, bytes that are not
UTF-8, malformed lines (each named by file and line), a file where no line is a query, non-decimal numbers
("0x10", "inf", "nan", "1e999"). Every stdout line is valid JSON; the exit status says what went wrong."""
import json
import os
import subprocess

import pytest

HERE = os.path.dirname(os.path.abspath(__file__))
MAP = os.path.join(HERE, "..", "data", "rooms.yaml")
GOOD = b"0.5 0.5 1.5 0.5\n"  # two free points of the rooms map (checked below)


def plan_binary():
    from catkin.find_in_workspaces import find_in_workspaces
    found = find_in_workspaces(["libexec"], project="tb3_fsr", path="plan")
    if not found:
        pytest.skip("the plan CLI is not built yet")
    return found[0]


def run(*args):
    r = subprocess.run([plan_binary(), "--map", MAP] + [str(a) for a in args], capture_output=True, timeout=60)
    objects = [json.loads(line.decode("utf-8")) for line in r.stdout.splitlines()]  # raises on invalid JSON
    return r.returncode, objects, r.stderr.decode("utf-8", "replace")


def queries(tmp_path, content):
    path = tmp_path / "queries.txt"
    path.write_bytes(content)
    return path


def test_good_queries_plan(tmp_path):
    code, objects, _ = run("--queries", queries(tmp_path, b"# a comment\n\n" + GOOD))
    assert code == 0
    assert [o["status"] for o in objects] == ["ok"]


def test_a_directory_is_a_clear_error(tmp_path):
    code, objects, err = run("--queries", tmp_path)
    assert code == 1 and objects == []
    assert "is a directory" in err and str(tmp_path) in err


def test_a_missing_file_is_a_clear_error(tmp_path):
    code, objects, err = run("--queries", tmp_path / "absent.txt")
    assert code == 1 and objects == []
    assert "cannot open" in err


def test_malformed_lines_name_the_file_and_the_line_and_bytes_that_are_not_utf8_stay_valid_json(tmp_path):
    path = queries(tmp_path, GOOD + b"0x10 0 1 1\n# note\n1 2 \xff\xfe 3\n1 2 3\n" + GOOD)
    code, objects, err = run("--queries", path)
    assert code == 0  # some lines are queries
    assert [o["status"] for o in objects] == ["ok", "invalid_request", "invalid_request", "invalid_request", "ok"]
    assert objects[1]["message"] == "%s:2: not a decimal number: '0x10'" % path
    assert objects[2]["message"] == "%s:4: not a decimal number: '\ufffd\ufffd'" % path
    assert objects[3]["message"] == "%s:5: expected 'sx sy gx gy', got 3 numbers" % path
    assert "%s:2:" % path in err and "%s:5:" % path in err


def test_no_well_formed_line_exits_non_zero(tmp_path):
    code, objects, err = run("--queries", queries(tmp_path, b"inf 0 1 1\nnan 0 1 1\n1e999 0 1 1\n0.5 0.5 1.5\n"))
    assert code == 3
    assert [o["status"] for o in objects] == ["invalid_request"] * 4
    assert "out of range: '1e999'" in objects[2]["message"]
    assert "no well-formed query" in err
    code, objects, _ = run("--queries", queries(tmp_path, b"# only a comment\n"))
    assert code == 3 and objects == []


@pytest.mark.parametrize("value", ["0x10", "inf", "nan", "1.5.2", "", "--"])
def test_options_take_decimals_only(value):
    code, objects, err = run("--start", value, "0.5", "--goal", "1.5", "0.5")
    assert code == 1 and objects == []
    assert "--start" in err


def test_valid_utf8_is_kept_and_a_bad_map_path_stays_valid_json(tmp_path):
    bad = tmp_path / "caf\u00e9 \udcff.yaml"  # valid UTF-8 and one byte (0xff) that is not
    r = subprocess.run([plan_binary(), "--map", os.fsencode(str(bad)), "--start", "0", "0", "--goal", "1", "1"],
                       capture_output=True, timeout=60)
    assert r.returncode == 2
    obj = json.loads(r.stdout.decode("utf-8"))
    assert obj["status"] == "bad_map"
    assert "caf\u00e9 \ufffd.yaml" in obj["message"]
