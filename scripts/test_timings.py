#!/usr/bin/env python3
"""Reads ctest's JUnit files (ctest --output-junit): counts for scripts/test.sh's summary,
per-case timings for docs/testing.md, and the COST lists of tests/test_costs.cmake.

  test_timings.py counts JUNIT            prints "passed failed skipped disabled"
  test_timings.py failures JUNIT          prints the names of the failed and skipped cases
  test_timings.py table JUNIT [N]         markdown rows of the N longest cases (default all)
  test_timings.py costs TREE JUNIT        cmake set() lines for TREE (normal, asan, tsan)
"""
import re
import sys
import xml.etree.ElementTree as ET


def cases(path):
    """(name, seconds, status) per case; a parameterized case's '  # GetParam() = ...' dropped."""
    out = []
    for case in ET.parse(path).getroot().iter("testcase"):
        name = re.sub(r"  # GetParam.*", "", case.get("name", ""))
        status = case.get("status", "")
        if status == "notrun" and case.find("skipped") is not None:
            status = "skipped"
        out.append((name, float(case.get("time", "0") or 0), status))
    return out


def main(argv):
    if len(argv) < 3:
        sys.exit(__doc__)
    command = argv[1]
    if command == "counts":
        c = cases(argv[2])
        passed = sum(1 for _, _, s in c if s == "run")
        failed = sum(1 for _, _, s in c if s in ("fail", "notrun"))
        skipped = sum(1 for _, _, s in c if s == "skipped")
        disabled = sum(1 for _, _, s in c if s == "disabled")
        print(passed, failed, skipped, disabled)
    elif command == "failures":
        for name, _, s in cases(argv[2]):
            if s in ("fail", "notrun", "skipped"):
                print(f"{name} ({s})")
    elif command == "table":
        c = sorted(cases(argv[2]), key=lambda t: -t[1])
        limit = int(argv[3]) if len(argv) > 3 else len(c)
        for name, seconds, s in c[:limit]:
            print(f"| `{name}` | {seconds:.1f} | {s} |")
    elif command == "costs":
        tree = argv[2]
        for name, seconds, s in sorted(cases(argv[3]), key=lambda t: -t[1]):
            if seconds >= 1.0:
                print(f'set("vdbmesh_cost_{tree}_{name}" {seconds:.0f})')
    else:
        sys.exit(__doc__)


if __name__ == "__main__":
    main(sys.argv)
