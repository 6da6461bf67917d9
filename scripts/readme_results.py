#!/usr/bin/env python3
"""The README's result tables are the studies' own, never retyped.

Each is a table of a report.md that `make demo` wrote (the study's C++ report code renders it from the run's
metrics), shipped in docs/results/<study>/ with that run's metrics.csv and the figures the report shows (the
README shows them too), and copied into the README between markers naming the report and the section:

    <!-- results: docs/results/real_arm/report.md, ## Link 1 -->
    | criterion | ... |
    <!-- /results -->

  scripts/readme_results.py update OUT    copy OUT/<study>/ (report.md, metrics.csv, the report's figures) into
                                          docs/results/<study>/, then rewrite the marked tables
  scripts/readme_results.py check         exit 1 when a marked table differs from its report (make test)
  scripts/readme_results.py compare OUT   say whether OUT's metrics.csv are the shipped ones (make demo)
"""
import filecmp
import pathlib
import re
import shutil
import sys

ROOT = pathlib.Path(__file__).resolve().parent.parent
README = ROOT / "README.md"
STUDIES = ["paper", "real_arm"]
# What a report links to in its own folder: its figures and diagrams.
LINKED = re.compile(r"\]\((?P<file>[^)/:]+)\)")
MARK = re.compile(r"^<!-- results: (?P<file>[^,]+), (?P<section>.+) -->$")
END = "<!-- /results -->"


def table_of(report: pathlib.Path, section: str) -> list[str]:
    """The first table under the heading `section` (a heading that starts with it: "## Link 1 (paper ...)")."""
    lines = report.read_text(encoding="utf-8").splitlines()
    for i, line in enumerate(lines):
        if line == section or line.startswith(section + " "):
            rows = []
            for row in lines[i + 1:]:
                if row.startswith("|"):
                    rows.append(row)
                elif rows or row.startswith("#"):
                    break
            if rows:
                return rows
    sys.exit(f"{report}: no table under a heading '{section}'")


def spliced(readme: str) -> str:
    """The README with every marked table replaced by its report's."""
    out, lines, i = [], readme.splitlines(), 0
    while i < len(lines):
        out.append(lines[i])
        m = MARK.match(lines[i])
        i += 1
        if not m:
            continue
        end = next((k for k in range(i, len(lines)) if lines[k] == END), None)
        if end is None:
            sys.exit(f"README.md:{i}: '{lines[i - 1]}' has no {END}")
        out.extend(table_of(ROOT / m["file"], m["section"]))
        i = end
    return "\n".join(out) + "\n"


def differences(old: str, new: str) -> list[str]:
    return [f"README.md:{n}: is   {a}\n  the report's {b}"
            for n, (a, b) in enumerate(zip(old.splitlines(), new.splitlines()), 1) if a != b]


def main(argv: list[str]) -> int:
    if len(argv) == 2 and argv[1] == "check":
        old = README.read_text(encoding="utf-8")
        new = spliced(old)
        if old == new:
            return 0
        print("\n".join(differences(old, new)) or "README.md: the marked tables differ in length from the reports")
        print("the README's result tables differ from docs/results/*/report.md: "
              "run scripts/readme_results.py update OUT after make demo")
        return 1
    if len(argv) == 3 and argv[1] in ("update", "compare"):
        out = pathlib.Path(argv[2])
        if argv[1] == "compare":
            same = all(filecmp.cmp(out / s / "metrics.csv", ROOT / "docs/results" / s / "metrics.csv", shallow=False)
                       for s in STUDIES)
            print("the README's result tables: " + ("this run's, to the bit" if same else
                  "from another run; scripts/readme_results.py update " + str(out) + " makes them this run's"))
            return 0
        for s in STUDIES:
            dest = ROOT / "docs/results" / s
            if dest.exists():
                shutil.rmtree(dest)
            dest.mkdir(parents=True)
            figures = LINKED.findall((out / s / "report.md").read_text(encoding="utf-8"))
            for f in ["report.md", "metrics.csv", *figures]:
                shutil.copyfile(out / s / f, dest / f)
        README.write_text(spliced(README.read_text(encoding="utf-8")), encoding="utf-8")
        return 0
    print(__doc__, file=sys.stderr)
    return 2


if __name__ == "__main__":
    sys.exit(main(sys.argv))
