"""hevsim.sweep releases the GIL: Python threads run while C++ sweeps."""

import threading
import time

import hevsim
from conftest import VEHICLE_FILES


def _sweep_while_counting(vehicles, cycles):
    """Runs one sweep while another thread stamps time.perf_counter() (every 16th turn
    of a loop); returns (sweep start, sweep end, the stamps)."""
    stamps = []
    stop = threading.Event()

    def count():
        n = 0
        while not stop.is_set():
            n += 1
            if n % 16 == 0:  # every 16th turn, to keep the list small
                stamps.append(time.perf_counter())

    t = threading.Thread(target=count)
    t.start()
    try:
        time.sleep(0.05)
        t0 = time.perf_counter()
        results = hevsim.sweep(vehicles, cycles, threads=1)
        t1 = time.perf_counter()
    finally:
        stop.set()
        t.join()
    assert len(results) == len(vehicles) * len(cycles)
    return t0, t1, stamps


def test_gil_released_during_sweep():
    # A run takes about 0.2 ms at -O1 on one core: 16 × 160 runs, some 0.5 s.
    # Built first: the builds (Python side) hold the GIL, the sweep must not.
    vehicles = [hevsim.load_vehicle(p) for p in VEHICLE_FILES[:16]]
    cycles = [hevsim.load_cycle(c) for c in ("udds", "hwfet", "us06", "la92")] * 40
    for _ in range(4):  # a fast machine: a longer sweep, until it takes >= 0.3 s
        t0, t1, stamps = _sweep_while_counting(vehicles, cycles)
        if t1 - t0 >= 0.3:
            break
        cycles = cycles * 2
    seconds = t1 - t0
    assert seconds >= 0.3, f"sweep too short to tell ({seconds:.3f} s)"
    # Only stamps well inside the sweep count: with the GIL held during the
    # C++ sweep, the counter could run only just before and just after it
    # (while the call enters and leaves), never in the middle 80 %.
    lo, hi = t0 + 0.1 * seconds, t1 - 0.1 * seconds
    inside = [s for s in stamps if lo < s < hi]
    assert len(inside) > 100, f"{len(inside)} stamps in the middle of a {seconds:.2f} s sweep"
    # And spread over that window, not one burst: no gap longer than a third of it.
    gaps = [b - a for a, b in zip([lo] + inside, inside + [hi])]
    assert max(gaps) < (hi - lo) / 3, f"counter stalled for {max(gaps):.3f} s of {hi - lo:.3f} s"


def test_threads_give_the_same_results():
    vehicles = VEHICLE_FILES[:4]
    one = hevsim.sweep(vehicles, ["udds", "hwfet"], threads=1)
    two = hevsim.sweep(vehicles, ["udds", "hwfet"], threads=2)
    assert one == two
    assert [(r.vehicle, r.cycle) for r in one] == [
        (hevsim.load_vehicle(v).id, c) for v in vehicles for c in ("udds", "hwfet")]
