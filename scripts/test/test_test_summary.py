"""The closing counts line of the test command, over gtest-, rostest- and pytest-style JUnit files."""
import os
import sys

sys.path.insert(0, os.path.join(os.path.dirname(__file__), ".."))
import test_summary  # noqa: E402

GTEST = """<?xml version="1.0"?><testsuites tests="3" failures="1">
<testsuite name="A"><testcase name="ok"/><testcase name="bad"><failure message="x"/></testcase>
<testcase name="off" status="notrun"/></testsuite></testsuites>"""
PYTEST = """<?xml version="1.0"?><testsuites><testsuite name="pytest" tests="3">
<testcase name="a"/><testcase name="b"><skipped/></testcase><testcase name="c"><error/></testcase>
</testsuite></testsuites>"""
MISSING = """<?xml version="1.0"?><testsuite tests="1" failures="1" errors="0" name="rostest"></testsuite>"""


def write(folder, name, text):
    path = folder / name
    path.write_text(text)
    return str(path)


def test_counts_each_outcome(tmp_path):
    assert test_summary.count_file(write(tmp_path, "g.xml", GTEST)) == (1, 1, 1)
    assert test_summary.count_file(write(tmp_path, "p.xml", PYTEST)) == (1, 1, 1)


def test_suite_error_without_cases_is_a_failure(tmp_path):
    assert test_summary.count_file(write(tmp_path, "m.xml", MISSING)) == (0, 1, 0)


def test_unparsable_file_is_a_failure(tmp_path):
    assert test_summary.count_file(write(tmp_path, "x.xml", "<testsuite")) == (0, 1, 0)


def test_main_sums_recursively_and_sets_exit_code(tmp_path, capsys):
    sub = tmp_path / "pkg"
    sub.mkdir()
    write(sub, "g.xml", GTEST)
    write(tmp_path, "p.xml", PYTEST)
    assert test_summary.main(["x", str(tmp_path)]) == 1
    assert capsys.readouterr().out.strip() == "2 passed, 2 failed, 2 skipped"
    ok = tmp_path / "ok"
    ok.mkdir()
    write(ok, "o.xml", '<testsuite><testcase name="fine"/></testsuite>')
    assert test_summary.main(["x", str(ok)]) == 0


def test_no_tests_is_a_failure(tmp_path):
    assert test_summary.main(["x", str(tmp_path)]) == 1


def test_rostest_counts_node_cases_and_nodes_that_never_reported(tmp_path):
    write(tmp_path, "rosunit-node.xml", '<testsuite><testcase name="a"/><testcase name="b"><failure/></testcase>'
                                        '</testsuite>')
    write(tmp_path, "rostest-node.xml", '<testsuite><testcase name="node"/></testsuite>')
    write(tmp_path, "rostest-silent.xml", '<testsuite><testcase name="silent"><failure/></testcase></testsuite>')
    assert test_summary.summarise(str(tmp_path)) == (1, 2, 0)
