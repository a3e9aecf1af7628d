"""The closing counts line of the test command, over gtest-, rostest- and pytest-style JUnit files."""
import os
import sys

sys.path.insert(0, os.path.join(os.path.dirname(__file__), ".."))
import test_summary  # noqa: E402

GTEST = """<?xml version="1.0"?><testsuites tests="3" failures="1">
<testsuite name="A"><testcase name="ok"/><testcase classname="A" name="bad"><failure message="x is 2"/></testcase>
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
    lines = capsys.readouterr().out.strip().splitlines()
    assert lines[-1] == "2 passed, 2 failed, 2 skipped"
    assert "FAILED %s: A.bad" % os.path.join("pkg", "g.xml") in lines
    assert "  x is 2" in lines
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


def test_failures_are_reported_with_the_head_of_their_traceback(tmp_path):
    trace = "\n".join("line %d" % i for i in range(40))
    write(tmp_path, "rosunit-t.xml", '<testsuite><testcase classname="T" name="t"><failure message="boom">%s'
                                     '</failure></testcase></testsuite>' % trace)
    write(tmp_path, "rostest-silent.xml", MISSING)
    write(tmp_path, "broken.xml", "<testsuite")
    reports = []
    assert test_summary.summarise(str(tmp_path), reports) == (0, 3, 0)
    text = "\n".join(reports)
    assert "FAILED rosunit-t.xml: T.t\n  boom\n  line 0\n" in text
    assert "line %d" % (test_summary.REPORT_LINES - 2) in text
    assert "line %d" % (test_summary.REPORT_LINES - 1) not in text
    assert "... (26 more lines)" in text
    assert "FAILED rostest-silent.xml: the suite reports 1 errors or failures and no test case" in text
    assert "FAILED broken.xml: unreadable" in text
