#!/usr/bin/python3
"""How low a segmentation's Rand Index error can go on classes of the Princeton Segmentation
Benchmark, and what stands in the way: two bounds measured from the human segmentations.

  psb_bounds.py PSB --classes Fish [--below 0,0.02,0.04,0.08] [--labels LDIR]

- The humans against each other: each human segmentation scored against the others of its
  mesh, with its segments under X of the faces merged into its largest (--below X): the error
  of a segmenter as consistent as a person that misses every part smaller than X. A class
  whose humans cut small parts (a fish's fins) is out of reach of a method that does not find
  them, however well it cuts the rest.
- With --labels LDIR (LDIR/N.seg, face labels with 0 the core, as `arges segment --seg`
  writes): the error of those labels and the best error reached by merging parts into the
  core, part by part while it improves, the choice made by looking at the humans (an oracle,
  not a method): how much a better choice of which parts to keep could gain over cutting them
  elsewhere.

Rand Index error as the benchmark's evaluator (and `arges seg-eval`) computes it: from the
contingency table of face counts, the pairs on which two labellings disagree over C(N, 2),
averaged over a mesh's humans, then over the meshes. Needs numpy only.
"""
import argparse
import collections
import pathlib
import sys

import numpy as np


def rand_index_error(a, b):
    """1 - Rand Index of two labellings of the same faces."""
    a = np.asarray(a)
    b = np.asarray(b)
    n = len(a)
    if n != len(b):
        raise ValueError(f"labellings of {n} and {len(b)} faces")
    if n < 2:
        return 0.0

    def pairs(counts):
        counts = np.asarray(list(counts), dtype=np.float64)
        return float((counts * (counts - 1) / 2).sum())

    joint = collections.Counter(zip(a.tolist(), b.tolist())).values()
    disagree = (pairs(collections.Counter(a.tolist()).values()) +
                pairs(collections.Counter(b.tolist()).values()) - 2 * pairs(joint))
    return disagree / (n * (n - 1) / 2)


def read_seg(path):
    try:
        return np.loadtxt(path, dtype=np.int64, ndmin=1)
    except ValueError as e:
        raise ValueError(f"{path}: not a .seg file (one integer label per line): {e}") from None


def merge_small(labels, below):
    """The labels with every segment of fewer than `below` of the faces merged into the
    largest segment."""
    labels = labels.copy()
    counts = collections.Counter(labels.tolist())
    largest = max(counts, key=lambda k: (counts[k], -k))
    for label, count in counts.items():
        if count < below * len(labels):
            labels[labels == label] = largest
    return labels


def humans_floor(humans, below):
    """Mean over the humans of one human's labels (small segments merged) against the others."""
    if len(humans) < 2:
        return None
    scores = []
    for k, h in enumerate(humans):
        merged = merge_small(h, below)
        scores.append(np.mean([rand_index_error(merged, o)
                               for j, o in enumerate(humans) if j != k]))
    return float(np.mean(scores))


def oracle_merge(labels, humans):
    """The labels' error and the least error reached by merging parts into the core (label 0)
    one at a time, the one that lowers the error most first, while one does."""
    def error(l):
        return float(np.mean([rand_index_error(l, h) for h in humans]))

    current = labels.copy()
    base = best = error(current)
    while True:
        step = None
        for part in sorted(set(current.tolist()) - {0}):
            trial = current.copy()
            trial[trial == part] = 0
            e = error(trial)
            if e < best:
                best, step = e, trial
        if step is None:
            return base, best
        current = step


def meshes_of(psb, classes):
    rows = (psb / "labels.tsv").read_text().splitlines()[1:]
    for line in rows:
        if not line.strip():
            continue
        path, cls = line.split("\t")
        if cls in classes:
            yield cls, pathlib.Path(path).stem


def main(argv=None):
    parser = argparse.ArgumentParser(description=__doc__.split("\n\n")[0],
                                     formatter_class=argparse.RawDescriptionHelpFormatter,
                                     epilog=__doc__.split("\n\n", 1)[1])
    parser.add_argument("psb", type=pathlib.Path, help="the benchmark's folder (labels.tsv, seg/)")
    parser.add_argument("--classes", required=True, help="comma-separated, e.g. Fish,Human")
    parser.add_argument("--below", default="0,0.02,0.04,0.08",
                        help="shares of the faces under which the humans' segments are merged")
    parser.add_argument("--labels", type=pathlib.Path, help="a folder of N.seg to bound")
    args = parser.parse_args(argv)
    classes = args.classes.split(",")
    below = [float(x) for x in args.below.split(",")]
    if not (args.psb / "labels.tsv").is_file():
        sys.exit(f"psb_bounds: {args.psb}/labels.tsv: no such file (the benchmark's folder?)")

    for cls in classes:
        floors = {x: [] for x in below}
        base, oracle = [], []
        for _, mesh in (m for m in meshes_of(args.psb, {cls})):
            folder = args.psb / "seg" / mesh
            humans = [read_seg(p) for p in sorted(folder.glob("*.seg"))]
            if not humans:
                print(f"psb_bounds: {folder}: no human segmentation", file=sys.stderr)
                continue
            for x in below:
                f = humans_floor(humans, x)
                if f is not None:
                    floors[x].append(f)
            if args.labels:
                path = args.labels / f"{mesh}.seg"
                if not path.is_file():
                    print(f"psb_bounds: {path}: missing, mesh skipped", file=sys.stderr)
                    continue
                labels = read_seg(path)
                if len(labels) != len(humans[0]):
                    print(f"psb_bounds: {path}: {len(labels)} labels for {len(humans[0])} faces, "
                          "mesh skipped", file=sys.stderr)
                    continue
                b, o = oracle_merge(labels, humans)
                base.append(b)
                oracle.append(o)
        humans_line = ", ".join(f"{np.mean(v):.3f}" + (f" (parts under {x:g} merged)" if x else "")
                                for x, v in floors.items() if v)
        line = f"{cls}: humans against each other {humans_line}"
        if base:
            line += (f"; labels {np.mean(base):.3f}, best merge into the core "
                     f"{np.mean(oracle):.3f} ({len(base)} meshes)")
        print(line)
    return 0


if __name__ == "__main__":
    sys.exit(main())
