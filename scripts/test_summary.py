#!/usr/bin/env python3
"""Counts test cases over the JUnit XML files under a folder (gtest, rostest, pytest) and prints one
closing line "N passed, N failed, N skipped". Exits 1 when anything failed or no test ran at all."""
import os
import sys
import xml.etree.ElementTree as ET


def count_file(path):
    """Returns (passed, failed, skipped) for one JUnit XML file; an unreadable file counts as one failure."""
    try:
        root = ET.parse(path).getroot()
    except ET.ParseError:
        return 0, 1, 0
    passed = failed = skipped = 0
    for case in root.iter("testcase"):
        if case.find("failure") is not None or case.find("error") is not None:
            failed += 1
        elif case.find("skipped") is not None or case.get("status") == "notrun":
            skipped += 1
        else:
            passed += 1
    # A suite-level error without test cases (e.g. a rostest whose node never reported) is a failure.
    if passed + failed + skipped == 0:
        errors = sum(int(s.get("errors", 0) or 0) + int(s.get("failures", 0) or 0)
                     for s in root.iter() if s.tag in ("testsuite", "testsuites"))
        failed += 1 if errors else 0
    return passed, failed, skipped


def summarise(folder):
    totals = [0, 0, 0]
    for dirpath, _, files in os.walk(folder):
        for name in sorted(files):
            if not name.endswith(".xml"):
                continue
            passed, failed, skipped = count_file(os.path.join(dirpath, name))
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
    passed, failed, skipped = summarise(argv[1])
    print("%d passed, %d failed, %d skipped" % (passed, failed, skipped))
    return 0 if failed == 0 and passed > 0 else 1


if __name__ == "__main__":
    sys.exit(main(sys.argv))
