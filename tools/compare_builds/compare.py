"""Compare two sets of runs of tools/compare_builds/run.sh: the CSVs of each run byte for byte
(header and rows; provenance lines starting with '#' skipped) and every summary.json field the
two have in common (timings, speeds, warnings' wording, version and commit left out).
Usage: python3 compare.py OLD_OUT NEW_OUT"""
import json, os, sys

SKIP = ("particle_steps", "wall_s", "warnings", "seconds", "git", "version", "stage")


def rows(path):
    with open(path) as f:
        return [l for l in f if not l.startswith("#")]


def common_differences(a, b, path=""):
    if isinstance(a, dict) and isinstance(b, dict):
        out = []
        for k in a:
            if k in b and not any(s in k for s in SKIP):
                out += common_differences(a[k], b[k], path + "." + k)
        return out
    return [] if a == b else [path]


old, new = sys.argv[1], sys.argv[2]
for name in sorted(os.listdir(old)):
    d = os.path.join(old, name)
    if not os.path.isdir(d):
        continue
    for f in ("timeseries.csv", "profile.csv"):
        if os.path.exists(os.path.join(d, f)):
            same = rows(os.path.join(d, f)) == rows(os.path.join(new, name, f))
            print(f"{name} {f} {'identical' if same else 'DIFFERS'}")
    sa = json.load(open(os.path.join(d, "summary.json")))
    sb = json.load(open(os.path.join(new, name, "summary.json")))
    diff = common_differences(sa, sb)
    print(f"{name} summary " + ("common fields identical" if not diff else f"{len(diff)} common fields differ: {diff[:6]}"))
