"""The deadlock watchdog (cosim.runtime.watchdog) on hand-made steps, without SUMO."""

from __future__ import annotations

from cosim.runtime.watchdog import Watchdog

DT_S = 0.1
TIMEOUT_S = 60.0
FACE_TO_FACE_M = 5.0  # issue 17: two vehicles stopped face to face about 5 m apart
QUEUE_GAP_M = 7.3  # a queue: vehicle length + standstill gap
CRUISE_MS = 10.0


def locked(t: float) -> dict[str, tuple[float, float, float]]:
    """A and B face to face on a two-way road, C queued behind A; everyone stopped."""
    return {
        "A": (0.0, 0.0, 0.0),
        "B": (FACE_TO_FACE_M, 1.0, 0.0),
        "C": (-QUEUE_GAP_M, 0.0, 0.0),
    }


def run(dog: Watchdog, world, seconds: float, arrivals_every_s: float | None = None):
    steps = round(seconds / DT_S)
    for k in range(1, steps + 1):
        t = k * DT_S
        arrived = 0
        if arrivals_every_s and k % round(arrivals_every_s / DT_S) == 0:
            arrived = 1
        found = dog.update(t, world(t), arrived)
        if found is not None:
            return found
    return None


def test_fires_on_a_circular_wait_and_names_it() -> None:
    found = run(Watchdog(TIMEOUT_S), locked, 2 * TIMEOUT_S)
    assert found is not None
    assert abs(found.t - TIMEOUT_S) <= 2 * DT_S
    assert set(found.cycle) == {"A", "B"}
    assert found.waits_for["C"] == "A"
    text = found.describe()
    assert "circular wait" in text
    assert "A -> B -> A" in text or "B -> A -> B" in text


def test_silent_while_vehicles_get_through() -> None:
    assert run(Watchdog(TIMEOUT_S), locked, 3 * TIMEOUT_S, arrivals_every_s=30.0) is None


def test_silent_while_everyone_moves() -> None:
    def moving(t: float):
        return {"A": (CRUISE_MS * t, 0.0, CRUISE_MS), "B": (-CRUISE_MS * t, 3.2, CRUISE_MS)}

    assert run(Watchdog(TIMEOUT_S), moving, 3 * TIMEOUT_S) is None


def test_a_vehicle_that_moved_restarts_its_wait() -> None:
    def creeping(t: float):
        world = locked(t)
        if t < TIMEOUT_S / 2:  # everyone crept until half the timeout
            world = {vid: (x, y, 0.5) for vid, (x, y, _) in world.items()}
        return world

    found = run(Watchdog(TIMEOUT_S), creeping, 2 * TIMEOUT_S)
    assert found is not None and found.t >= 1.5 * TIMEOUT_S - 2 * DT_S


def test_zero_disables() -> None:
    assert run(Watchdog(0.0), locked, 3 * TIMEOUT_S) is None
