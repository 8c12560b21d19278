# tests/python/test_interrupt.py: Ctrl-C during `index` raises KeyboardInterrupt promptly (not
# after the last mesh) and leaves the database whole (the batches completed kept, and saved),
# and a stopped index resumes.
import os
import signal
import threading
import time

import pytest

import arges


def ctrl_c_after(seconds):
    timer = threading.Timer(seconds, os.kill, (os.getpid(), signal.SIGINT))
    timer.start()
    return timer


def test_ctrl_c_stops_index_between_meshes(creatures, tmp_path):
    labels = creatures / "labels.tsv"
    full = arges.Database()
    full.index(labels, threads=1)
    db = arges.Database()
    timer = ctrl_c_after(0.3)
    start = time.monotonic()
    with pytest.raises(KeyboardInterrupt):
        db.index(labels, threads=1, save_every=1, save_to=tmp_path / "stopped.arges")
        time.sleep(5)  # not reached when index is stopped: the signal would land here
    timer.join()
    assert time.monotonic() - start < 2
    kept = len(db)
    assert 0 < kept < 9
    assert all(db.graph(i) == full.graph(i) for i in range(kept))
    assert len(arges.Database.open(tmp_path / "stopped.arges")) == kept  # saved as it stopped
    assert db.index(labels)["indexed"] == 9 - kept
    assert db.names == full.names

