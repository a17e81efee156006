"""Ctrl-C during run_until raises KeyboardInterrupt between two steps; the run continues from
there bit for bit as if it had never stopped."""
import os
import signal
import threading

import numpy as np
import pytest

import sievelab
from conftest import SMALL_BED


def test_keyboard_interrupt_leaves_a_state_that_continues_bit_identically():
    interrupted = sievelab.Simulation("default", SMALL_BED, threads=1)
    interrupted.settle()
    timer = threading.Timer(0.3, os.kill, (os.getpid(), signal.SIGINT))
    timer.start()
    try:
        with pytest.raises(KeyboardInterrupt):
            interrupted.run_until(100.0)  # hours of work: the signal comes long before its end
    finally:
        timer.cancel()
    steps = interrupted.step_count
    assert 0 < steps and interrupted.time_s < 100.0
    assert abs(interrupted.time_s - steps * interrupted.dt_s) < 1e-9  # a whole step's state
    interrupted.step(500)

    reference = sievelab.Simulation("default", SMALL_BED, threads=1)
    reference.step(steps + 500)
    assert interrupted.state_hash() == reference.state_hash()
    for key, column in reference.timeseries().items():
        np.testing.assert_array_equal(interrupted.timeseries()[key], column, err_msg=key)


def test_other_threads_run_while_it_steps():
    sim = sievelab.Simulation("default", SMALL_BED, threads=1)
    sim.settle()
    ticks = []
    stop = threading.Event()

    def count():
        while not stop.is_set():
            ticks.append(1)
            stop.wait(0.001)

    thread = threading.Thread(target=count)
    thread.start()
    try:
        sim.step(20000)  # long enough for the other thread to be scheduled on a loaded machine
    finally:
        stop.set()
        thread.join()
    assert len(ticks) > 5  # the GIL was released while stepping
