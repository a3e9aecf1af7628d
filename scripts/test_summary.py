#!/usr/bin/env python3
"""Counts test cases over the JUnit XML files under a folder (gtest, rostest, pytest) and prints one
closing line "N passed, N failed, N skipped", after the message of each failed case (CI keeps only the tail
of the output, where a failure's reason would otherwise be lost). Exits 1 when anything failed or no test ran."""
import os
import sys
import xml.etree.ElementTree as ET

REPORT_LINES = 15  # of each failure's message and traceback


def failure_report(where, case, outcome):
    """'FAILED where: case' and the head of the failure's message and traceback, indented."""
    text = "\n".join(t for t in (outcome.get("message", ""), outcome.text or "") if t.strip())
    lines = text.strip().splitlines()
    if len(lines) > REPORT_LINES:
        lines = lines[:REPORT_LINES] + ["... (%d more lines)" % (len(lines) - REPORT_LINES)]
    name = ".".join(n for n in (case.get("classname", ""), case.get("name", "")) if n)
    return "\n".join(["FAILED %s: %s" % (where, name)] + ["  " + line for line in lines])


def count_file(path, reports=None, where=None):
    """Returns (passed, failed, skipped) for one JUnit XML file; an unreadable file counts as one failure.
    Appends a report of each failure to reports when given, naming the file as where (default: path)."""
    where = where or path
    found = reports if reports is not None else []
    try:
        root = ET.parse(path).getroot()
    except ET.ParseError as e:
        found.append("FAILED %s: unreadable (%s)" % (where, e))
        return 0, 1, 0
    passed = failed = skipped = 0
    for case in root.iter("testcase"):
        outcome = case.find("failure")
        if outcome is None:
            outcome = case.find("error")
        if outcome is not None:
            failed += 1
            found.append(failure_report(where, case, outcome))
        elif case.find("skipped") is not None or case.get("status") == "notrun":
            skipped += 1
        else:
            passed += 1
    # A suite-level error without test cases (e.g. a rostest whose node never reported) is a failure.
    if passed + failed + skipped == 0:
        errors = sum(int(s.get("errors", 0) or 0) + int(s.get("failures", 0) or 0)
                     for s in root.iter() if s.tag in ("testsuite", "testsuites"))
        if errors:
            failed += 1
            found.append("FAILED %s: the suite reports %d errors or failures and no test case" % (where, errors))
    return passed, failed, skipped


def summarise(folder, reports=None):
    totals = [0, 0, 0]
    for dirpath, _, files in os.walk(folder):
        for name in sorted(files):
            if not name.endswith(".xml"):
                continue
            path = os.path.join(dirpath, name)
            passed, failed, skipped = count_file(path, reports, os.path.relpath(path, folder))
            # rostest writes each test node's cases to rosunit-*.xml and one case per node to rostest-*.xml,
            # which fails only when the node itself never reported: count only those failures from it.
            if name.startswith("rostest-"):
                passed = skipped = 0
            totals[0] += passed
            totals[1] += failed
            totals[2] += skipped
    return tuple(totals)


def main(argv):
    if len(argv) != 2:
        print("usage: test_summary.py RESULTS_DIR", file=sys.stderr)
        return 2
    reports = []
    passed, failed, skipped = summarise(argv[1], reports)
    for report in reports:
        print(report)
    print("%d passed, %d failed, %d skipped" % (passed, failed, skipped))
    return 0 if failed == 0 and passed > 0 else 1


if __name__ == "__main__":
    sys.exit(main(sys.argv))
