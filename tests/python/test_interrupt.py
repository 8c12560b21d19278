# tests/python/test_interrupt.py: Ctrl-C during `index` raises KeyboardInterrupt promptly (not
# after the last mesh) and leaves the database whole (every mesh finished kept, and saved),
# and a stopped index resumes; Ctrl-C cancels a distance matrix (and so an evaluation) at once.
import os
import signal
import struct
import threading
import time

import pytest

import arges


def ctrl_c_after(seconds):
    timer = threading.Timer(seconds, os.kill, (os.getpid(), signal.SIGINT))
    timer.start()
    return timer


def test_ctrl_c_stops_index_between_meshes(creatures, tmp_path):
    rows = [line.split("\t") for line in (creatures / "labels.tsv").read_text().split("\n")[1:]
            if line]
    full = arges.Database()
    full.index([str(creatures / p) for p, _ in rows], [c for _, c in rows], threads=1)
    # Eight copies of the 9 meshes under other names: the index takes seconds, far longer than
    # the 0.3 s before the signal, on any machine (the 9 alone could all finish first).
    copies = 8
    paths = [str(creatures / p) for _ in range(copies) for p, _ in rows]
    classes = [c for _ in range(copies) for _, c in rows]
    names = [f"{k}/{p}" for k in range(copies) for p, _ in rows]
    db = arges.Database()
    timer = ctrl_c_after(0.3)
    start = time.monotonic()
    with pytest.raises(KeyboardInterrupt):
        # One batch of all the meshes: those finished before the stop are kept all the same.
        db.index(paths, classes, names=names, threads=1, save_every=1000,
                 save_to=tmp_path / "stopped.arges")
        time.sleep(5)  # not reached when index is stopped: the signal would land here
    timer.join()
    assert time.monotonic() - start < 2
    kept = len(db)
    assert 0 < kept < len(paths)
    # The meshes finished, one thread in order, are the first ones, each as a whole run has it.
    assert db.names == names[:kept]
    assert all(db.graph(i) == full.graph(i % len(rows)) for i in range(kept))
    assert len(arges.Database.open(tmp_path / "stopped.arges")) == kept  # saved as it stopped
    assert db.index(paths, classes, names=names)["indexed"] == len(paths) - kept
    assert sorted(db.names) == sorted(names)


def fnv1a(data):
    h = 0xCBF29CE484222325
    for b in data:
        h = ((h ^ b) * 0x100000001B3) & 0xFFFFFFFFFFFFFFFF
    return h


def many_copies(one, n, out):
    """A database file of n copies of the single object of the file `one` (named o0, o1, ...,
    classes of 5): written as retrieval/database_file.hpp lays it out (version 8: the object's
    mesh fingerprint and ARG copied as they are), so that a large database costs no indexing."""
    data = one.read_bytes()
    at = 16  # magic, version, byte order mark
    for _ in range(7):  # policy, its parameters, segmentation, its parameters, repair, labels,
        # fusion
        at += 4 + struct.unpack_from("<I", data, at)[0]
    header, record = data[:at], data[at + 8:-16]  # one object; no skipped mesh, the checksum
    assert struct.unpack_from("<Q", data, at)[0] == 1 and data[-16:-8] == bytes(8)
    name_end = 4 + struct.unpack_from("<I", record, 0)[0]
    class_end = name_end + 4 + struct.unpack_from("<I", record, name_end)[0]
    graph = record[class_end + 8:]
    body = bytearray(header + struct.pack("<Q", n))
    for i in range(n):
        for text in (f"o{i}", f"k{i % 5}"):
            body += struct.pack("<I", len(text)) + text.encode()
        body += struct.pack("<Q", i) + graph
    body += struct.pack("<Q", 0)
    out.write_bytes(bytes(body) + struct.pack("<Q", fnv1a(body)))


@pytest.mark.parametrize("call", ["distance_matrix", "evaluate"])
def test_ctrl_c_cancels_the_distance_matrix(creatures, tmp_path, call):
    one = arges.Database(attributes="mpeg7")
    one.index([str(creatures / "c5_1.off")], ["k"], names=["o"])
    one.save(tmp_path / "one.arges")
    # Large enough (about 2 s whole) that the stop, polled every 50 ms, stands out under load.
    many_copies(tmp_path / "one.arges", 4000, tmp_path / "many.arges")
    db = arges.Database.open(tmp_path / "many.arges")
    assert len(db) == 4000 and db.graph(3999) == one.graph(0)
    start = time.monotonic()
    getattr(db, call)()
    whole = time.monotonic() - start
    timer = ctrl_c_after(whole / 20)
    start = time.monotonic()
    with pytest.raises(KeyboardInterrupt):
        getattr(db, call)()
        time.sleep(5)
    timer.join()
    stopped = time.monotonic() - start
    # Cancelled, not run to its end (which would take `whole` or more); the margin is for a
    # loaded machine, where the stop, polled every 50 ms, waits for the rows being computed.
    assert stopped < 0.8 * whole, (stopped, whole)
