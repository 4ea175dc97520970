#!/usr/bin/env python3
"""Loads rre's --format json and --format csv the way their users do, in one call each:
pandas.read_json(path) (records), pandas.read_json(path, dtype=False) to keep every digit as text,
and pandas.read_csv(path, comment="#"). Checks them against rre's own text output of the same run,
read here line by line without pandas: the same columns, the same rows, each cell's text the
same, and NaN exactly where the text writes NA.

    rre_formats.py RRE LEVELS_FILE      exit 1, naming the mode, if a load differs
"""
import json
import math
import subprocess
import sys
import tempfile

import pandas

MODES = [
    ["--var", "psi_mid", "--exact-column", "exact_mid"],
    ["--best", "--var", "psi_mid,psi_mean", "--exact-column", "exact_mid,exact_mean", "--table"],
    ["--gci", "--var", "psi_mid", "--table"],
    ["--lsq", "--var", "psi_mid,psi_mean", "--table"],
]


def text_table(text):
    """(header, rows) of a text table: the first non-comment line names the columns."""
    lines = [line for line in text.splitlines() if line.strip() and not line.startswith("#")]
    return lines[0].split(), [line.split() for line in lines[1:]]  # no cell holds a blank here


def main(rre, levels):
    failures = 0
    with tempfile.TemporaryDirectory() as work:
        for mode in MODES:
            label = " ".join(mode)
            text = subprocess.run([rre, levels, *mode], check=True, capture_output=True, text=True).stdout
            header, rows = text_table(text)
            json_path, csv_path = f"{work}/out.json", f"{work}/out.csv"
            subprocess.run([rre, levels, *mode, "--format", "json", "-o", json_path], check=True)
            subprocess.run([rre, levels, *mode, "--format", "csv", "-o", csv_path], check=True)
            problems = []
            frame = pandas.read_json(json_path)
            if list(frame.columns) != ["#provenance", "#comments"] + header:
                problems.append(f"read_json columns {list(frame.columns)}")
            if frame.shape[0] != len(rows):
                problems.append(f"read_json gives {frame.shape[0]} rows, the text {len(rows)}")
            exact = pandas.read_json(json_path, dtype=False)
            for r, row in enumerate(rows):
                for name, cell in zip(header, row):
                    got = exact[name][r]
                    if cell == "NA":
                        if not (got is None or (isinstance(got, float) and math.isnan(got))):
                            problems.append(f"row {r} {name}: NA in the text, {got!r} in JSON")
                    elif got != cell:
                        problems.append(f"row {r} {name}: {cell} in the text, {got!r} in JSON")
            with open(json_path, encoding="utf-8") as handle:
                records = json.load(handle)
            if any(record["#provenance"].replace(" --format json", "") != text.splitlines()[0][2:] for record in records):
                problems.append("the records do not carry the text's provenance")
            table = pandas.read_csv(csv_path, comment="#", dtype=str, keep_default_na=False)
            if list(table.columns) != header or table.values.tolist() != rows:
                problems.append("read_csv(comment='#') differs from the text")
            for problem in problems[:5]:
                print(f"rre_formats: rre {label}: {problem}")
            failures += bool(problems)
    print(f"rre_formats: {len(MODES) - failures} of {len(MODES)} rre modes load with pandas.read_json and read_csv")
    return 1 if failures else 0


if __name__ == "__main__":
    if len(sys.argv) != 3:
        print(__doc__.strip(), file=sys.stderr)
        sys.exit(2)
    sys.exit(main(sys.argv[1], sys.argv[2]))
