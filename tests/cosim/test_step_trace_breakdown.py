"""bench/step_trace.py's stages from hand-built trace events (microseconds as ns * 1000)."""

from __future__ import annotations

import sys
from pathlib import Path

import pytest

sys.path.insert(0, str(Path(__file__).resolve().parents[2] / "bench"))
import step_trace

US = 1000  # ns


def _events(step: int, t0: int, fleet_waits_at: int) -> tuple[list, list]:
    """One step: the sim puts at t0 + 100 us, the fleet takes the world at t0 + 200, decodes
    it by 210, computes 220-300, encodes by 310, its put returns at 330, the sim takes
    its done at 400 and has every answer at 420."""
    sim = [
        (t0, "s_start", step, ""), (t0 + 95 * US, "s_enc", step, ""),
        (t0 + 100 * US, "s_put0", step, ""), (t0 + 110 * US, "s_put1", step, ""),
        (t0 + 120 * US, "s_wait", step, ""), (t0 + 400 * US, "cb", -1, "fleet-1/done"),
        (t0 + 420 * US, "s_got", step, ""), (t0 + 500 * US, "s_end", step, ""),
    ]  # fmt: skip
    fleet = [
        (t0 + fleet_waits_at * US, "f_wait", step - 1, ""), (t0 + 200 * US, "cb", -1, "r/world"),
        (t0 + 210 * US, "f_dec", step, ""), (t0 + 220 * US, "f_start", step, ""),
        (t0 + 300 * US, "f_cols", step, ""), (t0 + 310 * US, "f_enc", step, ""),
        (t0 + 330 * US, "f_put", step, "fleet-1"),
    ]  # fmt: skip
    return sim, fleet


def test_the_stages_of_a_step_and_whether_the_fleet_was_blocked_before_the_put() -> None:
    s1, f1 = _events(1, 0, fleet_waits_at=50)  # blocked before the put at 100
    s2, f2 = _events(2, 1000 * US, fleet_waits_at=150)  # still busy when the world went out
    cols = step_trace.breakdown([s1 + s2, f1 + f2], 1, 3)
    assert cols["sim: world encode"] == pytest.approx([5, 5])
    assert cols["sim: world put"] == pytest.approx([10, 10])
    assert cols["sim: after its put, until it blocks"] == pytest.approx([10, 10])
    assert cols["fleet 1: world hop"] == pytest.approx([100, 100])
    assert cols["fleet 1: blocked when the world was put [%]"] == [100.0, 0.0]
    assert cols["fleet 1: world hop, when blocked before the put"] == pytest.approx([100])
    assert cols["fleet 1: of which: to the world decoded"] == pytest.approx([10, 10])
    assert cols["fleet 1: hand-over to its loop"] == pytest.approx([20, 20])
    assert cols["fleet 1: compute"] == pytest.approx([90, 90])
    assert cols["fleet 1: of which: done encode"] == pytest.approx([10, 10])
    assert cols["fleet 1: done put called to the sim's take"] == pytest.approx([90, 90])
    assert cols["sim: hand-over to its loop"] == pytest.approx([20, 20])


def test_a_done_is_matched_to_the_fleet_that_put_it_by_name() -> None:
    sim, fleet = _events(1, 0, fleet_waits_at=50)
    sim = [e for e in sim if e[1] != "cb"] + [(390 * US, "cb", -1, "fleet-2/done")]
    cols = step_trace.breakdown([sim, fleet], 1, 2)
    assert "fleet 1: done put called to the sim's take" not in cols  # fleet-2's done is not its


def test_the_cpu_marks_leave_the_stages_as_they_were_and_sum_over_processes(tmp_path) -> None:
    """Each ``s_start`` / ``f_start`` is followed by a ``cpu`` mark (the process's CPU ns
    and context switches in its key, cosim/bus/steptrace.py): the breakdown ignores it, and
    bench/lockstep.py's figures per step add each process's counts over its steps."""
    import lockstep

    s1, f1 = _events(1, 0, fleet_waits_at=50)
    s2, f2 = _events(2, 1000 * US, fleet_waits_at=150)
    plain = step_trace.breakdown([s1 + s2, f1 + f2], 1, 3)

    def with_cpu(events: list, start: str, cpu_ms: float) -> list:
        out = []
        for ev in events:
            out.append(ev)
            if ev[1] == start:
                cpu = int(ev[2] * cpu_ms * 1e6)
                out.append((ev[0] + 1, "cpu", ev[2], f"{cpu} {3 * ev[2]} {ev[2]}"))
        return out

    sim, fleet = with_cpu(s1 + s2, "s_start", 1.5), with_cpu(f1 + f2, "f_start", 0.25)
    assert step_trace.breakdown([sim, fleet], 1, 3) == plain
    for name, events in (("1.txt", sim), ("2.txt", fleet)):
        shifted = [(ns, kind, step + lockstep.TRACE_FROM, key) for ns, kind, step, key in events]
        shifted = [
            (
                ns,
                kind,
                step,
                " ".join(str(int(x) + 10**9) for x in key.split()) if kind == "cpu" else key,
            )
            for ns, kind, step, key in shifted
        ]  # a process's counts at its first step are not 0: only differences count
        (tmp_path / name).write_text("".join(f"{a} {b} {c} {d}\n" for a, b, c, d in shifted))
    assert lockstep.cpu_per_step(tmp_path) == pytest.approx((1.75, 6.0, 2.0), abs=1e-9)
