"""Long calls release the GIL and stop on Ctrl-C: a Python thread keeps running during run_task;
SIGINT to a process inside run_task or run_sweep ends it with KeyboardInterrupt within seconds;
an interrupted sweep leaves its unfinished runs missing and the next call finishes them."""
import os
import pathlib
import signal
import subprocess
import sys
import textwrap
import threading
import time

import emusim
from conftest import SHORT_HANDWHEEL, shipped_task_copy

# SIGINT 2 s into the call; the contract gives about a second to stop; a loaded machine (ctest
# -j2 beside other builds) doubles that; 5 s is still far below the run's own length (45 s).
SIGINT_AFTER_S = 2.0
STOP_WITHIN_S = 5.0


def test_run_task_releases_the_gil():
    ticks = []
    stop = threading.Event()

    def count():
        while not stop.is_set():
            ticks.append(time.monotonic())
            time.sleep(0.01)

    counter = threading.Thread(target=count)
    counter.start()
    try:
        start = time.monotonic()
        # About 3 s on an idle machine (10 s loaded): a 1 s turn, then 5 s held.
        emusim.run_task("handwheel", conditions=["rigid_suited"], turn_duration=1.0, settle_duration=5.0)
        end = time.monotonic()
    finally:
        stop.set()
        counter.join()
    during = [t for t in ticks if start <= t <= end]
    assert end - start > 1.0, "the run was too short to tell"
    # Held GIL: no tick during the call, one gap of the whole call (over 1 s). Released: a tick
    # every 10 ms; a loaded machine (load average 11 on 2 cores) delays some, so gaps up to 0.5 s
    # and a tick per 100 ms on average are allowed.
    assert len(during) >= (end - start) / 0.1, (len(during), end - start)
    gaps = [b - a for a, b in zip([start] + during, during + [end])]
    assert max(gaps) < 0.5, max(gaps)


def interrupted(code, cwd, ready=None):
    """Runs CODE in a child interpreter, sends SIGINT SIGINT_AFTER_S after it prints 'started'
    (or, with READY, once READY() is true, polled for up to a minute), returns (exit code, stdout,
    stderr, seconds from the signal to the exit)."""
    script = textwrap.dedent("""
        import signal, sys
        signal.signal(signal.SIGINT, signal.default_int_handler)   # even if ctest ignores SIGINT
        import emusim
        print("started", flush=True)
        try:
    """) + textwrap.indent(textwrap.dedent(code), "    ") + textwrap.dedent("""
        except KeyboardInterrupt:
            print("KeyboardInterrupt", flush=True)
            sys.exit(42)
        print("finished", flush=True)
    """)
    child = subprocess.Popen([sys.executable, "-c", script], cwd=cwd, stdout=subprocess.PIPE,
                             stderr=subprocess.PIPE, text=True, env=os.environ.copy())
    try:
        line = child.stdout.readline()
        assert line == "started\n", line + child.stderr.read()
        if ready is None:
            time.sleep(SIGINT_AFTER_S)
        else:
            deadline = time.monotonic() + 60
            while not ready() and child.poll() is None and time.monotonic() < deadline:
                time.sleep(0.02)
        assert child.poll() is None, "the call ended before the signal: make it longer"
        child.send_signal(signal.SIGINT)
        sent = time.monotonic()
        out, err = child.communicate(timeout=30)
        return child.returncode, out, err, time.monotonic() - sent
    finally:
        if child.poll() is None:
            child.kill()
            child.wait()


def test_ctrl_c_stops_run_task(tmp_path):
    # The shipped handwheel as it is: 44 s of motion, about 45 s of computing.
    code, out, err, seconds = interrupted(
        'emusim.run_task("handwheel", conditions=["rigid_suited"])\n', tmp_path)
    assert code == 42, (code, out, err)
    assert out.endswith("KeyboardInterrupt\n"), out
    assert seconds < STOP_WITHIN_S, seconds


def test_ctrl_c_stops_run_sweep_and_a_second_call_resumes(tmp_path):
    # Four runs of about 2 s each (5 s loaded: a 1 s turn, 4 s held) on one thread; SIGINT as
    # soon as the first is complete, so that one is kept and the others are not.
    shipped_task_copy("handwheel", tmp_path, turn_duration=1, settle_duration=4)
    sweep = tmp_path / "sweep.csv"
    sweep.write_text("parameter,value,unit,source\n"
                     "task,handwheel.csv,-,the shipped handwheel shortened\n"
                     "conditions,rigid_suited,-,one condition\n"
                     "grid:wheel_mass,1 2 3 4,kg,four runs\n")
    out_dir = tmp_path / "out"
    runs = [f"r{i:04d}" for i in range(4)]
    finished = lambda: {r for r in runs if (out_dir / "runs" / r / "DONE").exists()}
    code, out, err, seconds = interrupted(
        f'emusim.run_sweep({str(sweep)!r}, {str(out_dir)!r}, jobs=1)\n', tmp_path,
        ready=lambda: len(finished()) >= 1)
    assert code == 42, (code, out, err)
    assert seconds < STOP_WITHIN_S, seconds
    done = finished()
    assert 1 <= len(done) < 4, done
    assert not (out_dir / "sweep.csv").exists() or "missing" in (out_dir / "sweep.csv").read_text()
    stamps = {r: os.stat(out_dir / "runs" / r / "DONE").st_mtime_ns for r in done}

    table = emusim.run_sweep(str(sweep), str(out_dir), jobs=1)
    assert set(table["status"]) == {"ok"}
    assert sorted(set(table["run_id"])) == runs
    assert all((out_dir / "runs" / r / "DONE").exists() for r in runs)
    # The runs finished before the interrupt were kept, not redone.
    assert {r: os.stat(out_dir / "runs" / r / "DONE").st_mtime_ns for r in done} == stamps
