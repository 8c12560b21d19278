#!/usr/bin/python3
"""A copy of classes of the Princeton Segmentation Benchmark as a scanner would give them:
every mesh subdivided (each triangle into four, the human segmentations carried over) and/or
its vertices moved along their normals by noise, so that `arges seg-eval` measures how a
segmentation holds on denser and noisier surfaces than the benchmark's.

  psb_perturbed.py PSB OUT --classes Human,Fish [--subdivide] [--noise 0.3] [--seed 7]

--noise X moves each vertex along its normal by Gaussian noise of X times the mesh's mean edge
length (after subdivision). OUT gets labels.tsv, off/N.off and seg/N/N_K.seg, laid out as the
benchmark, and its limbs.tsv when PSB has one. Needs numpy only.
"""
import argparse
import pathlib
import shutil
import sys

import numpy as np


def read_off(path):
    try:
        return _parse_off(path, path.read_text().split())
    except (IndexError, ValueError) as e:
        if str(e).startswith(str(path)):
            raise
        raise ValueError(f"{path}: not a valid OFF file ({e})") from None


def _parse_off(path, tokens):
    if not tokens or tokens[0] != "OFF":
        raise ValueError(f"{path}: not an OFF file")
    nv, nf = int(tokens[1]), int(tokens[2])
    at = 4
    V = np.array(tokens[at:at + 3 * nv], dtype=np.float64).reshape(nv, 3)
    at += 3 * nv
    F = np.empty((nf, 3), dtype=np.int64)
    for f in range(nf):
        if tokens[at] != "3":
            raise ValueError(f"{path}: face {f} is not a triangle")
        F[f] = [int(x) for x in tokens[at + 1:at + 4]]
        at += 4
    return V, F


def subdivide(V, F):
    """Each triangle into four at its edges' midpoints; face f becomes faces 4f .. 4f + 3."""
    edges = np.sort(np.concatenate([F[:, [0, 1]], F[:, [1, 2]], F[:, [2, 0]]]), axis=1)
    unique, index = np.unique(edges, axis=0, return_inverse=True)
    index = index.reshape(-1)
    mid = len(V) + index.reshape(3, -1).T  # the midpoints of (a, b), (b, c), (c, a)
    V = np.vstack([V, (V[unique[:, 0]] + V[unique[:, 1]]) / 2])
    a, b, c = F.T
    ab, bc, ca = mid.T
    F = np.stack([np.stack([a, ab, ca], 1), np.stack([ab, b, bc], 1),
                  np.stack([ca, bc, c], 1), np.stack([ab, bc, ca], 1)], 1).reshape(-1, 3)
    return V, F


def add_noise(V, F, share, rng):
    """Each vertex moved along its (area-weighted) normal by N(0, share * mean edge length)."""
    length = np.linalg.norm(V[F[:, [1, 2, 0]]] - V[F], axis=2).mean()
    normals = np.zeros_like(V)
    face = np.cross(V[F[:, 1]] - V[F[:, 0]], V[F[:, 2]] - V[F[:, 0]])
    for k in range(3):
        np.add.at(normals, F[:, k], face)
    normals /= np.maximum(np.linalg.norm(normals, axis=1, keepdims=True), 1e-300)
    return V + normals * rng.normal(0, share * length, len(V))[:, None]


def write_off(path, V, F):
    with open(path, "w") as out:
        out.write(f"OFF\n{len(V)} {len(F)} 0\n")
        np.savetxt(out, V, fmt="%.9g")
        np.savetxt(out, np.hstack([np.full((len(F), 1), 3), F]), fmt="%d")


def main(argv=None):
    parser = argparse.ArgumentParser(description=__doc__.split("\n\n")[0],
                                     formatter_class=argparse.RawDescriptionHelpFormatter,
                                     epilog=__doc__.split("\n\n", 1)[1])
    parser.add_argument("psb", type=pathlib.Path, help="the benchmark's folder")
    parser.add_argument("out", type=pathlib.Path, help="the folder of the copy (created)")
    parser.add_argument("--classes", required=True, help="comma-separated, e.g. Human,Fish")
    parser.add_argument("--subdivide", action="store_true", help="each triangle into four")
    parser.add_argument("--noise", type=float, default=0, help="share of the mean edge length")
    parser.add_argument("--seed", type=int, default=7)
    args = parser.parse_args(argv)
    classes = set(args.classes.split(","))
    labels = args.psb / "labels.tsv"
    if not labels.is_file():
        sys.exit(f"psb_perturbed: {labels}: no such file (the benchmark's folder?)")
    rng = np.random.default_rng(args.seed)
    (args.out / "off").mkdir(parents=True, exist_ok=True)
    rows = ["path\tclass"]
    for line in labels.read_text().splitlines()[1:]:
        if not line.strip():
            continue
        path, cls = line.split("\t")
        if cls not in classes:
            continue
        mesh = pathlib.Path(path).stem
        try:
            V, F = read_off(args.psb / path)
        except (OSError, ValueError) as e:
            sys.exit(f"psb_perturbed: {e}")
        repeat = 1
        if args.subdivide:
            V, F = subdivide(V, F)
            repeat = 4
        if args.noise > 0:
            V = add_noise(V, F, args.noise, rng)
        write_off(args.out / "off" / f"{mesh}.off", V, F)
        segs = args.out / "seg" / mesh
        segs.mkdir(parents=True, exist_ok=True)
        for seg in sorted((args.psb / "seg" / mesh).glob("*.seg")):
            human = np.loadtxt(seg, dtype=np.int64, ndmin=1)
            if len(human) * repeat != len(F):
                sys.exit(f"psb_perturbed: {seg}: {len(human)} labels for {len(F) // repeat} faces")
            np.savetxt(segs / seg.name, np.repeat(human, repeat), fmt="%d")
        rows.append(f"off/{mesh}.off\t{cls}")
    (args.out / "labels.tsv").write_text("\n".join(rows) + "\n")
    if (args.psb / "limbs.tsv").is_file():
        shutil.copy(args.psb / "limbs.tsv", args.out / "limbs.tsv")
    print(f"psb_perturbed: {len(rows) - 1} meshes in {args.out}")
    return 0


if __name__ == "__main__":
    sys.exit(main())
