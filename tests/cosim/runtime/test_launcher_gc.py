"""The stepping loop runs with what existed before it frozen out of the collector's
passes, and leaves the collector as it found it (also when the loop is interrupted)."""

from __future__ import annotations

import gc

from cosim.runtime.launcher import step_until


class _Sim:
    """Stands in for SimNode: counts steps and what the collector has frozen at each."""

    dt = 0.1

    def __init__(self, interrupt_at: int | None = None) -> None:
        self.step_index = 0
        self.frozen: list[int] = []
        self.interrupt_at = interrupt_at

    def step(self) -> dict:
        if self.step_index == self.interrupt_at:
            raise KeyboardInterrupt
        self.frozen.append(gc.get_freeze_count())
        self.step_index += 1
        return {"t": self.step_index * self.dt}


def test_steps_run_frozen_and_the_freeze_is_undone() -> None:
    gc.unfreeze()
    before = object()  # exists before the loop: frozen with everything else
    sim = _Sim()
    assert step_until(sim, 3, 0.3, None) is False
    assert len(sim.frozen) == 3
    assert all(n > 0 for n in sim.frozen)  # the objects alive before the first step
    assert gc.get_freeze_count() == 0
    del before


def test_an_interrupted_loop_unfreezes_too() -> None:
    gc.unfreeze()
    sim = _Sim(interrupt_at=2)
    assert step_until(sim, 5, 0.5, None) is True
    assert sim.step_index == 2
    assert gc.get_freeze_count() == 0
