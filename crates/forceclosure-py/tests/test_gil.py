"""The batch call releases the GIL: a Python thread makes progress during a call on
2,000,000 grasps."""

from __future__ import annotations

import threading
import time

import numpy as np

import forceclosure as fc


def test_a_python_thread_runs_during_a_long_call() -> None:
    rng = np.random.default_rng(1)
    contacts = rng.uniform(-1, 1, (2_000_000, 3, 4))
    ticks = [0]
    stop = threading.Event()

    def count() -> None:
        while not stop.is_set():
            ticks[0] += 1
            time.sleep(0.001)

    t = threading.Thread(target=count)
    t.start()
    time.sleep(0.05)
    before = ticks[0]
    started = time.perf_counter()
    verdicts = fc.is_force_closure(contacts, 0.5, threads=1)
    elapsed = time.perf_counter() - started
    during = ticks[0] - before
    stop.set()
    t.join()
    assert isinstance(verdicts, np.ndarray) and verdicts.shape == (2_000_000,)
    # With the GIL held the thread could not tick at all; released, it ticks about once a
    # millisecond (allow a slow, loaded machine a tenth of that).
    assert elapsed > 0.05, elapsed
    assert during >= elapsed * 1000 * 0.1, (during, elapsed)


def test_a_long_call_answers_ctrl_c() -> None:
    import signal
    import subprocess
    import sys

    # The default Ctrl-C handler whatever the parent left: a process started in the
    # background of a non-interactive shell inherits SIGINT ignored, and Python then
    # installs no handler (a CI run launched that way failed here, the call finishing).
    script = (
        "import signal, time, numpy as np, forceclosure as fc\n"
        "signal.signal(signal.SIGINT, signal.default_int_handler)\n"
        "c = np.random.default_rng(2).uniform(-1, 1, (200_000, 6, 4))\n"
        "print('ready', flush=True)\n"
        "t = time.perf_counter()\n"
        "try:\n"
        "    fc.min_friction(c, threads=1)\n"
        "    print('finished', time.perf_counter() - t, flush=True)\n"
        "except KeyboardInterrupt:\n"
        "    print('interrupted', time.perf_counter() - t, flush=True)\n"
    )
    p = subprocess.Popen([sys.executable, "-c", script], stdout=subprocess.PIPE, text=True)
    assert p.stdout is not None
    assert p.stdout.readline().strip() == "ready"
    time.sleep(1.0)
    sent = time.perf_counter()
    p.send_signal(signal.SIGINT)
    out = p.stdout.read()
    p.wait(timeout=60)
    answered = time.perf_counter() - sent
    assert out.startswith("interrupted"), out
    # 200,000 minimal frictions of six contacts take many seconds (about 14 here; three
    # contacts became too fast to be interrupted: 0.7 s for 400,000); the signal is
    # answered within one chunk of 1,024 of them.
    assert answered < 2.0, answered
