"""The fleet's compiled substep path equals the plain substep loop, and is partition independent.

``Fleet.step`` runs each substep as one compiled tracker call up to the filter, one
compiled filter call and one compiled tracker call that integrates and tallies. The
plain loop below is the specification it replaced (``nominal_into`` -> snapshot
``extrapolate`` -> ``SafetyFilter.filter`` -> ``limit_advance_into``, numpy
reductions of the filter's outputs): the two agree bit for bit on a scene where the
filter acts. Splitting the vehicles over several fleets (each sees the others only
through the snapshot) changes no trajectory by a single bit, with vehicles joining
while others are filtered.
"""

from __future__ import annotations

import math

import numpy as np
import pytest

from cbf import FilterParams, FilterStatus, SafetyFilter
from cosim.control.fleet import Fleet, Snapshot, Vehicle, extrapolate, tracking_error
from planner import Trajectory
from tracker.fleet_kernel import FleetKernel
from tracker.params import BicycleParams, InputLimits, TrackerParams

DT_CTRL_S = 0.01
SUBSTEPS = 10
DT_SUMO_S = DT_CTRL_S * SUBSTEPS
STEPS = 45  # 4.5 s: the four vehicles meet at the centre at about 3 s
# plans start off the grid of round numbers: a batch offset search that rounds shows
PLAN_START_S = -1.0 / 3.0
LATE_STEP = 12  # a5 joins at this step, while the filter acts on the others
BACKEND_TOL = 1e-6  # cvxpy + Clarabel reference vs the exact fast QP [SI units]
APPROACH_M = 30.0
SPEED_MPS = 10.0


def line(
    x0: float, y0: float, psi: float, speed: float, duration: float = 20.0, start: float = 0.0
) -> Trajectory:
    """Straight reference along heading psi at constant speed, at (x0, y0) at t = 0.

    The profile starts at ``start`` [s] (<= 0), ``-start * speed`` metres behind.
    """
    c, s = math.cos(psi), math.sin(psi)
    back = -start * speed
    return Trajectory.from_arrays(
        {
            "path_breaks": np.array([0.0, speed * duration + back]),
            "path_coefficients": np.array(
                [[[0.0, 0.0]], [[0.0, 0.0]], [[c, s]], [[x0 - back * c, y0 - back * s]]]
            ),
            "profile_breaks": np.array([start, start + duration]),
            "profile_coefficients": np.array([[0.0], [0.0], [speed], [0.0]]),
        }
    )


def scene():
    """Four automated vehicles converging on the origin, two SUMO-driven ones beside them."""
    plans = {}
    for k, psi in enumerate((0.0, 0.5 * math.pi, math.pi, 1.5 * math.pi)):
        x0, y0 = -APPROACH_M * math.cos(psi), -APPROACH_M * math.sin(psi)
        plans[f"a{k}"] = line(x0, y0, psi, SPEED_MPS + 0.3 * k, start=PLAN_START_S)
    # joins later behind a0, on its lane: the fleets' vehicle sets change mid-scene
    plans["a5"] = line(-APPROACH_M - 8.0, 0.0, 0.0, SPEED_MPS + 1.0, start=PLAN_START_S)
    human = {  # id -> (X, U): state and held input
        "h0": (np.array([-20.0, 3.5, 0.0, 9.0, 0.0, 0.0]), np.array([0.5, 0.0])),
        "h1": (np.array([3.5, 25.0, -0.5 * math.pi, 8.0, 0.0, 0.01]), np.array([-1.0, 0.0])),
    }
    return plans, human


def make_fleet(backend: str = "fast") -> Fleet:
    plant = BicycleParams()
    kernel = FleetKernel(plant, plant, TrackerParams(horizon=0.3, alpha=20.0), InputLimits())
    return Fleet(kernel, SafetyFilter(FilterParams(), backend=backend), DT_CTRL_S, SUBSTEPS)


def start_state(trajectory: Trajectory, t: float = 0.0) -> np.ndarray:
    X = np.zeros(6)
    X[:2] = trajectory.position(t)
    X[2] = float(trajectory.heading(t))
    X[3] = float(trajectory.speed(t))
    return X


def plain_step(fleet: Fleet, safety: SafetyFilter, t0: float, world: Snapshot) -> dict:
    """The substep loop as it was before the compiled path: one call per piece."""
    ids = tuple(sorted(fleet.vehicles))
    N, n, dt = len(ids), fleet.substeps, fleet.dt
    X = np.array([fleet.vehicles[i].X for i in ids])
    U = np.array([fleet.vehicles[i].U for i in ids])
    times = t0 + dt * np.arange(n + 1)
    R, Rdot = fleet._references(ids, times + fleet.horizon)
    R, Rdot = np.ascontiguousarray(R), np.ascontiguousarray(Rdot)
    M = world.X.shape[0]
    automated = np.concatenate([np.ones(N, dtype=bool), world.automated])
    identity = np.concatenate(
        [[world.rows.get(i, -1 - q) for q, i in enumerate(ids)], np.arange(M)]
    ).astype(np.int64)
    neighbour = np.concatenate([np.zeros(N, dtype=bool), np.ones(M, dtype=bool)])
    Phi_all = np.zeros((N + M, 2))
    phi, udot = np.empty((N, 2)), np.empty((N, 2))
    status = np.zeros((n, N), dtype=np.int8)
    intervention, slack = np.zeros((n, N)), np.zeros((n, N))
    barrier, distance = np.full((n, N), math.inf), np.full((n, N), math.inf)
    for j in range(n):
        fleet.kernel.nominal_into(X, U, R[:, j].copy(), Rdot[:, j].copy(), dt, phi)
        X_all = np.concatenate([X, extrapolate(world.X, world.U, j * dt)])
        U_all = np.concatenate([U, world.U])
        Phi_all[:N] = phi
        res = safety.filter(X_all, U_all, Phi_all, automated, np.arange(N), identity, neighbour)
        udot[:] = res.udot
        status[j], slack[j] = res.status, res.slack
        barrier[j] = res.h1.min(axis=1, initial=math.inf)
        distance[j] = res.distance.min(axis=1, initial=math.inf)
        fleet.kernel.limit_advance_into(X, U, udot, dt)
        intervention[j] = np.abs(udot - phi).max(axis=1)
    ref, vel = fleet._references(ids, np.array([times[-1]]))
    ref, vel = ref[:, 0], vel[:, 0]
    error = np.stack(tracking_error(X, ref, vel, np.zeros(N)), axis=1)
    for q, vid in enumerate(ids):
        v = fleet.vehicles[vid]
        v.X, v.U, v.udot = X[q].copy(), U[q].copy(), udot[q].copy()
    return {
        "X": X,
        "U": U,
        "udot": udot.copy(),
        "reference": ref,
        "error": error,
        "counts": [(status == code).sum(axis=0) for code in FilterStatus],
        "intervention": intervention.max(axis=0),
        "slack": slack.max(axis=0),
        "barrier": barrier.min(axis=0),
        "distance": distance.min(axis=0),
    }


def as_plain(steps) -> dict:
    """The compiled path's VehicleSteps in the layout of plain_step."""
    return {
        "X": np.array([s.X for s in steps]),
        "U": np.array([s.U for s in steps]),
        "udot": np.array([s.udot for s in steps]),
        "reference": np.array([s.reference for s in steps]),
        "error": np.array([s.error for s in steps]),
        "intervention": np.array([s.intervention for s in steps]),
        "slack": np.array([s.slack for s in steps]),
        "barrier": np.array([s.barrier for s in steps]),
        "distance": np.array([s.distance for s in steps]),
    }


def counts_by_name(counts) -> dict[str, np.ndarray]:
    return {
        "active": counts[FilterStatus.ACTIVE],
        "hold": counts[FilterStatus.HOLD],
        "infeasible": counts[FilterStatus.INFEASIBLE],
        "invalid": counts[FilterStatus.INVALID_INPUT],
    }


def snapshot(states: dict[str, tuple[np.ndarray, np.ndarray]], automated: set[str]) -> Snapshot:
    ids = sorted(states)
    return Snapshot(
        np.array([states[i][0] for i in ids]),
        np.array([states[i][1] for i in ids]),
        np.array([i in automated for i in ids]),
        {vid: r for r, vid in enumerate(ids)},
    )


def drive(fleets: list[Fleet], plans: dict, human: dict, steps: int = STEPS, late=("a5",)):
    """Run the scene; vehicle ``a<k>`` lives in ``fleets[k % len(fleets)]``; the ``late``
    ones join at LATE_STEP from their plan's position then (SUMO drives them before).

    Returns the per-step {id: VehicleStep} of every fleet merged.
    """
    home = {vid: fleets[k % len(fleets)] for k, vid in enumerate(sorted(plans))}
    for vid, trajectory in plans.items():
        if vid not in late:
            X0 = start_state(trajectory)
            home[vid].add(Vehicle(vid, X0, np.zeros(2), np.zeros(2), trajectory, 0))
    states = {vid: (start_state(tr), np.zeros(2)) for vid, tr in plans.items()} | dict(human)
    history = []
    for k in range(steps):
        t = k * DT_SUMO_S
        if k == LATE_STEP:
            for vid in late:
                X0 = start_state(plans[vid], t)
                home[vid].add(Vehicle(vid, X0, np.zeros(2), np.zeros(2), plans[vid], 0))
                states[vid] = (X0, np.zeros(2))
        world = snapshot(states, set(plans))
        out = {s.id: s for f in fleets for s in f.step(t, world)}
        history.append(out)
        states = {vid: (s.X, s.U) for vid, s in out.items()} | {
            vid: (extrapolate(X[None], U[None], DT_SUMO_S)[0], U)
            for vid, (X, U) in states.items()
            if vid not in out
        }
    return history


def test_compiled_substeps_equal_the_plain_loop_bit_for_bit() -> None:
    plans, human = scene()
    fast, plain = make_fleet(), make_fleet()
    reference_filter = SafetyFilter(FilterParams())
    for vid, trajectory in plans.items():
        for f in (fast, plain):
            f.add(Vehicle(vid, start_state(trajectory), np.zeros(2), np.zeros(2), trajectory, 0))
    states = {vid: (start_state(tr), np.zeros(2)) for vid, tr in plans.items()} | dict(human)
    active = 0
    for k in range(STEPS):
        t = k * DT_SUMO_S
        world = snapshot(states, set(plans))
        got = fast.step(t, world)
        want = plain_step(plain, reference_filter, t, world)
        mine = as_plain(got)
        for key in ("X", "U", "udot", "reference", "error", "intervention", "slack", "barrier"):
            assert np.array_equal(mine[key], want[key]), (k, key)
        assert np.array_equal(mine["distance"], want["distance"]), k
        for name, counted in counts_by_name(want["counts"]).items():
            assert np.array_equal([getattr(s, name) for s in got], counted), (k, name)
        active += sum(s.active for s in got)
        states = {s.id: (s.X, s.U) for s in got} | {
            vid: (extrapolate(X[None], U[None], DT_SUMO_S)[0], U)
            for vid, (X, U) in states.items()
            if vid in human
        }
    assert active > 0  # the filter acted in the scene, so its path was compared


@pytest.mark.parametrize("n_fleets", [2, 4])
def test_a_vehicle_moves_the_same_whichever_fleet_hosts_it(n_fleets: int) -> None:
    """Bit for bit, with a5 joining while the filter acts. Fails (step 0, a1's X) with the
    reference evaluation that depended on the vehicle's row in the fleet's
    TrajectoryBatch (the offset search's rounding; 3.8e-7 m in four_way_dense). Warm
    starts kept per row instead of per vehicle did not change a bit in this scene."""
    plans, human = scene()
    one = drive([make_fleet()], plans, human)
    split = drive([make_fleet() for _ in range(n_fleets)], plans, human)
    active_after_join = 0
    for k, (a, b) in enumerate(zip(one, split, strict=True)):
        assert a.keys() == b.keys()
        for vid in a:
            for field in ("X", "U", "udot", "reference"):
                assert np.array_equal(getattr(a[vid], field), getattr(b[vid], field)), (
                    k,
                    vid,
                    field,
                    getattr(a[vid], field) - getattr(b[vid], field),
                )
            assert (a[vid].active, a[vid].infeasible) == (b[vid].active, b[vid].infeasible)
            active_after_join += a[vid].active if k >= LATE_STEP else 0
    assert "a5" in one[-1] and active_after_join > 0  # the join happened while filtering


def test_reference_backend_takes_the_same_path() -> None:
    """The cvxpy backend goes through SafetyFilter.filter; one step agrees with the fast one."""
    plans, human = scene()
    fast = drive([make_fleet()], plans, human, steps=2)
    reference = drive([make_fleet("reference")], plans, human, steps=2)
    for a, b in zip(fast, reference, strict=True):
        for vid in a:
            assert np.abs(a[vid].X - b[vid].X).max() <= BACKEND_TOL
            assert np.abs(a[vid].udot - b[vid].udot).max() <= BACKEND_TOL


def test_fleet_without_filter_tracks_and_reports_no_filter_activity() -> None:
    plans, _ = scene()
    plant = BicycleParams()
    kernel = FleetKernel(plant, plant, TrackerParams(horizon=0.3, alpha=20.0), InputLimits())
    fleet = Fleet(kernel, None, DT_CTRL_S, SUBSTEPS)
    trajectory = plans["a0"]
    fleet.add(Vehicle("a0", start_state(trajectory), np.zeros(2), np.zeros(2), trajectory, 0))
    for k in range(STEPS):
        (s,) = fleet.step(k * DT_SUMO_S, Snapshot.empty())
        assert (s.active, s.hold, s.infeasible, s.invalid, s.slack) == (0, 0, 0, 0, 0.0)
        assert math.isinf(s.barrier) and math.isinf(s.distance)
        assert s.qp_us == 0.0 and s.nr_us > 0.0
    assert s.error[0] < 0.01  # tracks a straight line at constant speed to a centimetre
