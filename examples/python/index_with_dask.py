#!/usr/bin/env python3
"""examples/python/index_with_dask.py: `arges index` spread over a Dask cluster.

    index_with_dask.py LABELS -o DB [--scheduler ADDRESS] [--workers N] [--shards S]
                       [--tool ARGES] [-- INDEX OPTIONS...]

Each of S shards (default: one per worker) is one task running `arges index LABELS -o
DB.shards/I.arges --shard I/S --threads 1 INDEX OPTIONS` on a worker: the very code of a single
run, so the shards merged (`arges merge`) are the database one `arges index` would write. A shard
whose task fails (the tool's exit status 1 or 2, a crash) or whose worker is lost is computed
again, on another worker if need be (Dask's retries and rescheduling); `arges index` resumes the
shard file a lost attempt saved. Without --scheduler, a local cluster of N worker processes
(default 2) of one thread each. The shard files and DB must be on a file system every worker
sees (a local cluster's are). Exit status: 0, or the tool's 3 when some meshes were skipped (the
merged database lists them), 1 on an error.
"""
import argparse
import os
import pathlib
import shutil
import subprocess
import sys

from distributed import Client, LocalCluster, as_completed

# Attempts of a shard's task beyond the first; a lost worker's task is rescheduled by Dask
# without counting here (up to distributed.scheduler.allowed-failures).
RETRIES = 2


def index_shard(tool, labels, shard_file, shard, shards, options):
    """One shard, on a worker: `arges index --shard I/S`; returns (shard, exit status, stderr).
    Exit status 3 (done, some meshes skipped) is a success; others raise, for a retry."""
    r = subprocess.run([tool, "index", labels, "-o", shard_file, "--shard", f"{shard}/{shards}",
                        "--threads", "1", *options], capture_output=True, text=True)
    if r.returncode not in (0, 3):
        raise RuntimeError(f"shard {shard}/{shards}: arges index exited {r.returncode}: "
                           f"{r.stderr.strip()}")
    return shard, r.returncode, r.stderr


def main():
    parser = argparse.ArgumentParser(description=__doc__.splitlines()[0],
                                     epilog="Options after -- go to arges index.")
    parser.add_argument("labels", type=pathlib.Path, help="the labels file (TSV or .cla)")
    parser.add_argument("-o", dest="db", type=pathlib.Path, required=True, help="the database")
    parser.add_argument("--scheduler", help="a running Dask scheduler's address")
    parser.add_argument("--workers", type=int, default=2, help="local cluster workers (2)")
    parser.add_argument("--shards", type=int, help="shards (default: one per worker)")
    parser.add_argument("--tool", default=os.environ.get("ARGES_TOOL") or shutil.which("arges"),
                        help="the arges tool (default: $ARGES_TOOL, else arges on PATH)")
    argv = sys.argv[1:]
    options = argv[argv.index("--") + 1:] if "--" in argv else []
    a = parser.parse_args(argv[:argv.index("--")] if "--" in argv else argv)
    if not a.tool:
        parser.error("no arges tool: --tool ARGES")
    tool = str(pathlib.Path(a.tool).resolve())
    labels = str(a.labels.resolve())
    shard_dir = a.db.resolve().with_name(a.db.name + ".shards")
    shard_dir.mkdir(exist_ok=True)

    cluster = None if a.scheduler else LocalCluster(n_workers=a.workers, threads_per_worker=1,
                                                    processes=True, dashboard_address=None)
    with Client(a.scheduler or cluster) as client:
        shards = a.shards or len(client.scheduler_info()["workers"]) or a.workers
        files = [str(shard_dir / f"{i}.arges") for i in range(shards)]
        futures = [client.submit(index_shard, tool, labels, files[i], i, shards, options,
                                 key=f"arges-index-shard-{i}-of-{shards}", retries=RETRIES,
                                 pure=False)
                   for i in range(shards)]
        skipped = False
        for future in as_completed(futures):
            shard, status, stderr = future.result()
            skipped |= status == 3
            print(f"shard {shard}/{shards}: {stderr.strip().splitlines()[-1]}", file=sys.stderr)
    if cluster:
        cluster.close()
    r = subprocess.run([tool, "merge", *files, "-o", str(a.db)], capture_output=True,
                       text=True)
    sys.stderr.write(r.stderr)
    if r.returncode != 0:
        return 1
    return 3 if skipped else 0


if __name__ == "__main__":
    sys.exit(main())
