"""Compares the image digests of two vgBench runs: compare_digests.py BEFORE_DIR AFTER_DIR.

Each row of results.csv carries window_digest (the window capture) and float_digest (ours:
RenderToImage's floats). Rows are matched by scene, projection, technique and configuration;
the exit status is 0 when every row of both runs is present in the other with equal digests,
1 otherwise (each difference is listed). Runs with python3 or pvpython."""
import csv
import sys


def load(directory):
    with open(directory + "/results.csv", newline="") as f:
        return {(r["scene"], r["projection"], r["technique"], r["config"]):
                (r["window_digest"], r["float_digest"]) for r in csv.DictReader(f)}


def main(argv):
    if len(argv) != 3:
        print(__doc__.splitlines()[0])
        return 2
    before, after = load(argv[1]), load(argv[2])
    differ = [k for k in before if k in after and before[k] != after[k]]
    missing = sorted(set(before) ^ set(after))
    same = len(before) - len(differ) - len(set(before) - set(after))
    print(f"{len(before)} rows before, {len(after)} after: {same} identical, {len(differ)} "
          f"different, {len(missing)} in one run only")
    for k in differ:
        print("different:", " | ".join(k), before[k], "->", after[k])
    for k in missing:
        print("in one run only:", " | ".join(k))
    return 0 if not differ and not missing else 1


if __name__ == "__main__":
    sys.exit(main(sys.argv))
