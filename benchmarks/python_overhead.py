#!/usr/bin/env python3
"""benchmarks/python_overhead.py: what a call through the Python module costs over the C++ call
on the same mesh: segment, and a query on a small database.

    PYTHONPATH=build/python /usr/bin/python3 benchmarks/python_overhead.py build/bin/arges [--repeat N]

The C++ side is the tool's own timing of the same work (`arges segment --json`: the stages of
the segmentation; `arges query --json`: the graph of the query mesh and the query), the median
of N runs; the Python side the wall time of the call (median of N), which also converts the
arrays, builds the topology (the tool counts it in its reading), releases the GIL and starts
the call's thread. Meshes: generated creatures of 4000 vertices (`arges creature`), the
database 20 of them (four kinds); then a database of --objects objects (those 20 ARGs again
and again) queried by the tool and from Python."""
import argparse
import json
import pathlib
import statistics
import subprocess
import tempfile
import time

import arges


def tool_json(tool, *args):
    out = subprocess.run([tool, *map(str, args)], check=True, capture_output=True, text=True)
    return json.loads(out.stdout)


def wall_ms(call, repeat):
    times = []
    for _ in range(repeat):
        start = time.perf_counter()
        call()
        times.append(1000 * (time.perf_counter() - start))
    return statistics.median(times)


def main():
    parser = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    parser.add_argument("tool", help="the arges tool (build/bin/arges)")
    parser.add_argument("--repeat", type=int, default=10)
    parser.add_argument("--objects", type=int, default=100000,
                        help="the size of the large database (default 100000)")
    a = parser.parse_args()
    with tempfile.TemporaryDirectory() as d:
        folder = pathlib.Path(d)
        lines = ["path\tclass"]
        for k in (2, 3, 5, 8):
            for s in range(1, 6):
                subprocess.run([a.tool, "creature", folder / f"c{k}_{s}.off", "--limbs", str(k),
                                "--bend", f"0.{s}", "--jitter", "0.1", "--seed", str(s)],
                               check=True, capture_output=True)
                lines.append(f"c{k}_{s}.off\tlimbs{k}")
        (folder / "labels.tsv").write_text("\n".join(lines) + "\n")
        mesh = folder / "c5_1.off"
        V, F, _ = arges.read_mesh(mesh)

        runs = [tool_json(a.tool, "segment", mesh, "--json") for _ in range(a.repeat)]
        cpp_stages = statistics.median(
            sum(v for k, v in r["timings_ms"].items() if k != "read") for r in runs)
        cpp_read = statistics.median(r["timings_ms"]["read"] for r in runs)
        py_stages = statistics.median(
            sum(arges.segment(V, F).timings_ms.values()) for _ in range(a.repeat))
        py_segment = wall_ms(lambda: arges.segment(V, F), a.repeat)
        print(f"mesh: {len(V)} vertices, {len(F)} faces; medians of {a.repeat} runs")
        print(f"segment   C++ stages {cpp_stages:8.2f} ms (tool; its read+topology {cpp_read:.2f} ms)"
              f" | Python call {py_segment:8.2f} ms, of which stages {py_stages:.2f} ms:"
              f" overhead {py_segment - py_stages:.2f} ms")

        db_file = folder / "db.arges"
        subprocess.run([a.tool, "index", folder / "labels.tsv", "-o", db_file], check=True,
                       capture_output=True)
        db = arges.Database.open(db_file)
        runs = [tool_json(a.tool, "query", db_file, mesh, "-k", 10, "--json")
                for _ in range(a.repeat)]
        cpp_graph = statistics.median(r["time_ms"]["graph"] for r in runs)
        cpp_query = statistics.median(r["time_ms"]["query"] for r in runs)
        g = db.arg_of(V, F)
        py_arg = wall_ms(lambda: db.arg_of(V, F), a.repeat)
        py_query_arg = wall_ms(lambda: db.query_arg(g, 10), a.repeat * 10)
        py_query = wall_ms(lambda: db.query(V, F, 10), a.repeat)
        print(f"query     C++ graph {cpp_graph:8.2f} ms + query {cpp_query:.3f} ms (tool, {len(db)}"
              f" objects) | Python arg_of {py_arg:.2f} ms, query_arg {py_query_arg:.3f} ms"
              f" (overhead {py_query_arg - cpp_query:.3f} ms), query(V, F) {py_query:.2f} ms")

        # A large database: the 20 objects' ARGs added again and again under other names (each
        # added from Python as an ARG, Database.add), saved, then the same query by the tool
        # and from Python.
        big = arges.Database()
        graphs = [(o.name, o.class_, o.arg) for o in db]
        start = time.perf_counter()
        for r in range(a.objects // len(graphs)):
            for name, cls, graph in graphs:
                big.add(f"{name}#{r}", graph, cls=cls)
        add_s = time.perf_counter() - start
        big_file = folder / "big.arges"
        big.save(big_file)
        runs = [tool_json(a.tool, "query", big_file, mesh, "-k", 10, "--json")
                for _ in range(a.repeat)]
        cpp_big = statistics.median(r["time_ms"]["query"] for r in runs)
        py_big = wall_ms(lambda: big.query_arg(g, 10), a.repeat)
        print(f"query of {len(big)}: C++ query {cpp_big:.2f} ms (tool) | Python query_arg"
              f" {py_big:.2f} ms (overhead {py_big - cpp_big:.2f} ms, {py_big / cpp_big:.2f}x);"
              f" {len(big)} add() calls took {add_s:.1f} s")


if __name__ == "__main__":
    main()
