#!/usr/bin/env python3
"""Compare two run folders byte for byte: poses.csv, drag_samples.csv, esc_commands.csv and esc_state.csv.

usage: compare_runs.py RUN_A RUN_B
Exit 0 when every one of those files is byte-identical in both folders (every column of every row,
as written with %.17g); otherwise names the first file and line that differ. "Bit-identical" in
upwash means exactly this, not positions within a tolerance.
"""
import sys

FILES = ["poses.csv", "drag_samples.csv", "esc_commands.csv", "esc_state.csv"]


def first_difference(path_a, path_b):
    with open(path_a, "rb") as fa, open(path_b, "rb") as fb:
        line = 0
        while True:
            la, lb = fa.readline(), fb.readline()
            line += 1
            if la != lb:
                return line, la.decode(errors="replace").rstrip(), lb.decode(errors="replace").rstrip()
            if not la:
                return None


def main(argv):
    if len(argv) != 2:
        sys.exit(__doc__)
    rows = 0
    for name in FILES:
        a, b = f"{argv[0]}/{name}", f"{argv[1]}/{name}"
        try:
            diff = first_difference(a, b)
        except OSError as e:
            sys.exit(f"{e.filename}: {e.strerror}")
        if diff:
            line, la, lb = diff
            sys.exit(f"{name} differs at line {line}:\n  {argv[0]}: {la or '(end of file)'}\n  {argv[1]}: {lb or '(end of file)'}")
        with open(a, "rb") as f:
            rows += sum(1 for _ in f) - 1
    print(f"{', '.join(FILES)}: byte-identical ({rows} rows)")


if __name__ == "__main__":
    main(sys.argv[1:])
