"""The safety filter's infeasible substeps of co-simulation run folders, split by the
partner of the row that made each step infeasible: a SUMO-driven vehicle or an automated one.

    python bench/infeasible_partners.py RUN_DIR [RUN_DIR ...] [--events]

Nothing is simulated. For every record row with ``cbf_infeasible > 0`` (the substeps of the
SUMO step that ended at its time ``t``) the filter's rows of that vehicle are rebuilt from
the record's snapshot of the step's start (``t - dt_sumo``), as the fleet builds them
(cosim/control/fleet.py): the ego's state, every vehicle of the snapshot as a neighbour
(extrapolated to the substep at constant acceleration and yaw rate), the cooperative flags
(automated and not in the fallback at the last step), the relation rule's beside table
(:func:`cosim.control.relations.beside_rows`) and, with ``cbf.crossing_barrier =
"backup"``, the backup rows of automated crossing pairs (:func:`cbf.barriers.backup_rows`).
Substep 0 is exact but for the ego's nominal rate, which the record does not hold (the
rows are affine in it, so whether a row can be met inside the input box does not depend on
it; taken as 0). Later substeps are approximate (the ego's state interpolated between the
two records); they are tried, in order, only when substep 0 is feasible.

The binding row of an infeasible replay is the row with the least margin
``max over the input box of G v - b`` (negative: it cannot be met alone). Each step's
substeps are counted to its binding row's partner: ``sumo`` or ``automated``, and by the
row's kind (``spacing``: the h1 chain or the cone; ``backup``; ``lateral``: a beside pair),
by the ego's role in a crossing pair (``first`` / ``later`` at the heading lines' meeting
point, ``not crossing``: parallel, opposing or beside), and apart the substeps against an
automated partner flagged in the fallback at the last step (it counts as not cooperating:
against it the ego takes the whole correction and a crossing pair keeps h1, not the backup
row); ``unresolved`` where no replayed substep is infeasible (the step counted to its
least-margin row all the same, in ``unresolved_nearest``). The last line is JSON:
a list, one object per run.
"""

from __future__ import annotations

import argparse
import dataclasses
import json
import math
import sys
import tempfile
from pathlib import Path

import numpy as np

from cbf._kernel_core import CONE_OPPOSING_TOL, finite_rows
from cbf.barriers import assemble_rows, backup_rows, crossing_roles
from cbf.results import FilterStatus
from cbf.safety_filter import SafetyFilter, crossing_table
from cosim.control.fleet import extrapolate
from cosim.control.relations import PairRule, beside_rows, crossing_pairs
from cosim.report.recorder import read_table
from cosim.scenario.loader import SCENARIO_ROOT, Scenario, load_scenario
from cosim.sumo.junction import lane_relations

COLUMNS_X = ("x", "y", "psi", "vx", "vy", "omega")


def run_scenario(run_dir: Path) -> Scenario:
    """The run's resolved scenario (``config.json``); a file it names that no longer exists
    (a worktree removed since) is taken from the shipped scenario of the same name."""
    config = run_dir / "config.json"
    if not config.is_file():
        raise SystemExit(f"{run_dir}: no config.json (expected a co-simulation run folder)")
    doc = json.loads(config.read_text())
    shipped = Path(SCENARIO_ROOT) / str(doc.get("name", ""))
    missing = False
    for key, path in doc.get("files", {}).items():
        if path and not Path(path).is_file():
            alt = shipped / Path(path).name
            if not alt.is_file():
                raise SystemExit(f"{run_dir}: files.{key} = {path} not found, nor {alt}")
            doc["files"][key] = str(alt)
            missing = True
    if not missing:
        return load_scenario(config)
    with tempfile.TemporaryDirectory() as tmp:
        path = Path(tmp) / "config.json"
        path.write_text(json.dumps(doc))
        return load_scenario(path)


class Record:
    """A record's ``vehicles`` table (its columns as lists: ``to_pydict()``), indexed by step."""

    @classmethod
    def of_run(cls, run_dir: Path) -> Record:
        return cls(read_table(run_dir, "vehicles").to_pydict())

    def __init__(self, t: dict[str, list]) -> None:
        self.step = np.asarray(t["step"], dtype=np.int64)
        self.t = np.asarray(t["t"], dtype=np.float64)
        self.id = list(t["id"])
        self.automated = np.asarray(t["automated"], dtype=bool)
        self.lane = [x or "" for x in t["lane"]]
        self.movement = [x or "" for x in t["movement"]]
        self.X = np.column_stack([np.asarray(t[c], dtype=np.float64) for c in COLUMNS_X])
        self.U = np.column_stack([np.asarray(t[c], dtype=np.float64) for c in ("a", "delta")])
        self.size = np.column_stack(
            [np.asarray(t[c], dtype=np.float64) for c in ("length", "width")]
        )
        self.infeasible = np.nan_to_num(np.asarray(t["cbf_infeasible"], dtype=np.float64))
        order = np.argsort(self.step, kind="stable")
        steps, first = np.unique(self.step[order], return_index=True)
        bounds = np.append(first, order.size)
        self._rows = {int(s): order[bounds[k] : bounds[k + 1]] for k, s in enumerate(steps)}

    def rows(self, step: int) -> np.ndarray:
        return self._rows.get(step, np.zeros(0, dtype=np.int64))


def _margins(G: np.ndarray, b: np.ndarray, lo: np.ndarray, hi: np.ndarray) -> np.ndarray:
    """Per row, ``max over lo <= v <= hi of G v - b``."""
    return np.maximum(G * lo, G * hi).sum(axis=1) - b


def replay_step(
    rec: Record, scenario: Scenario, rule: PairRule, flt: SafetyFilter, row: int
) -> dict:
    """The binding row of the infeasible step recorded in ``row`` (module docstring)."""
    prm = flt.params
    step, vid = int(rec.step[row]), rec.id[row]
    snap = rec.rows(step - 1)
    ids = [rec.id[r] for r in snap]
    if vid not in ids:
        return {
            "t": float(rec.t[row]),
            "vehicle": vid,
            "substeps": int(rec.infeasible[row]),
            "error": "not in the step's snapshot",
        }
    e = ids.index(vid)
    Xs = np.nan_to_num(rec.X[snap])
    Us = np.nan_to_num(rec.U[snap])
    automated = rec.automated[snap]
    fallback = rec.infeasible[snap] > 0
    coop = automated & ~fallback
    lanes = [rec.lane[r] for r in snap]
    movements = [rec.movement[r] for r in snap]
    sizes = rec.size[snap]
    beside = beside_rows(rule, [e], Xs, lanes, movements, sizes, offset=1)
    # the fleet's crossing table (cosim.control.relations.crossing_pairs): with the backup
    # option only its pairs get the backup row
    table = None
    if prm.crossing_barrier == "backup":
        table = crossing_pairs(
            rule, [e], Xs, lanes, movements, sizes, 1, coop, prm.sensing_radius,
            prm.cone_heading_tol,
        )  # fmt: skip
    xtab, related = crossing_table(table, 1, Xs.shape[0] + 1)
    M = Xs.shape[0]
    n_sub = scenario.run.substeps
    dt = scenario.run.dt_ctrl
    x_end, u_end = rec.X[row], rec.U[row]
    ident = np.concatenate([[e], np.arange(M)]).astype(np.int64)
    nbok = np.concatenate([[False], np.ones(M, dtype=bool)])
    coop_all = np.concatenate([[True], coop])
    ctrl = np.zeros(1, dtype=np.int64)
    vec = dataclasses.replace(prm, backup_rows="python").vector()
    K = prm.max_neighbours
    best = None
    for j in range(n_sub):
        w = j / n_sub
        X_all = np.vstack([(1 - w) * Xs[e] + w * x_end, extrapolate(Xs, Us, j * dt)])
        U_all = np.vstack([(1 - w) * Us[e] + w * u_end, Us])
        Phi_all = np.zeros((M + 1, 2))
        res = flt.filter(X_all, U_all, Phi_all, coop_all, ctrl, ident, nbok, beside, table)
        G, b = np.empty((1, K, 2)), np.empty((1, K))
        nbr, dist = np.empty((1, K), dtype=np.int64), np.empty((1, K))
        H1, H2 = np.empty((1, K)), np.empty((1, K))
        lo, hi = np.empty((1, 2)), np.empty((1, 2))
        hold = np.empty(1, dtype=bool)
        valid = np.empty(M + 1, dtype=bool)
        finite_rows(X_all, U_all, Phi_all, valid)
        assemble_rows(
            X_all, U_all, Phi_all, coop_all, ident, nbok, valid, ctrl, vec,
            G, b, nbr, dist, H1, H2, lo, hi, hold, beside, xtab, related,
        )  # fmt: skip
        G0, b0 = G.copy(), b.copy()
        if prm.crossing_barrier == "backup":
            backup_rows(
                X_all, U_all, Phi_all, coop_all, ctrl, nbr, beside, prm, G, b, hold, table
            )  # fmt: skip
        used = nbr[0] >= 0
        if not used.any():
            continue
        marg = np.where(used, _margins(G[0], b[0], lo[0], hi[0]), np.inf)
        k = int(np.argmin(marg))
        infeasible = int(res.status[0]) == FilterStatus.INFEASIBLE
        j_nb = int(nbr[0, k]) - 1  # snapshot row of the partner
        on_beside = beside.shape[0] > 0 and np.any(beside[:, 1] == nbr[0, k])
        if on_beside:
            kind = "lateral"
        elif not (np.array_equal(G0[0, k], G[0, k]) and b0[0, k] == b[0, k]):
            kind = "backup"
        else:
            kind = "spacing"
        xe, xp = X_all[0], X_all[j_nb + 1]
        # a crossing pair as cbf.barriers.backup_rows tells one (headings outside the cone's
        # gates), whoever is automated; the later one at the heading lines' meeting point
        dpsi = xe[2] - xp[2]
        opposing = math.cos(dpsi) < 0.0 and abs(math.sin(dpsi)) <= math.sin(CONE_OPPOSING_TOL)
        crossing = abs(math.sin(dpsi)) > math.sin(prm.cone_heading_tol) and not opposing
        with np.errstate(divide="ignore", invalid="ignore"):
            _, ego_later = crossing_roles(xe[:2], xe[2], xe[3], xp[:2], xp[2], xp[3], 0.0)
        found = {
            "t": float(rec.t[row]),
            "vehicle": vid,
            "substeps": int(rec.infeasible[row]),
            "replay_substep": j,
            "replay_infeasible": infeasible,
            "partner": ids[j_nb],
            "partner_automated": bool(automated[j_nb]),
            "partner_in_fallback": bool(fallback[j_nb]),
            "row": kind,
            "role": ("later" if ego_later else "first") if crossing else "not crossing",
            "distance_m": float(dist[0, k]),
            "h1": float(H1[0, k]),
            "margin": float(marg[k]),
            "rows_infeasible_alone": int(np.count_nonzero(marg < 0)),
        }
        if best is None:
            best = found
        if infeasible:
            return found
    if best is None:
        return {
            "t": float(rec.t[row]),
            "vehicle": vid,
            "substeps": int(rec.infeasible[row]),
            "error": "no row",
        }
    return best


def replayer(scenario: Scenario) -> tuple[PairRule, SafetyFilter]:
    """The fleet's relation rule and the run's filter (rows placed by the reference
    :func:`cbf.barriers.backup_rows`, the same bits as the compiled ones)."""
    prm = scenario.cbf
    rule = PairRule(
        lane_relations(scenario.files.net),
        scenario.envelope.rule_params(),
        margin=prm.margin,
        braking_decel=prm.braking_decel,
        barrier_offset=prm.barrier_offset,
    )
    return rule, SafetyFilter(dataclasses.replace(prm, backup_rows="python"))


def partners(run_dir: Path) -> dict:
    """The split of one run folder (module docstring)."""
    scenario = run_scenario(run_dir)
    prm = scenario.cbf
    rule, flt = replayer(scenario)
    rec = Record.of_run(run_dir)
    events = [replay_step(rec, scenario, rule, flt, int(r)) for r in np.flatnonzero(rec.infeasible)]
    split = {"sumo": 0, "automated": 0, "unresolved": 0}
    rows: dict[str, int] = {}
    roles: dict[str, int] = {}
    in_fallback = 0  # substeps against an automated partner flagged in the fallback
    nearest = {"sumo": 0, "automated": 0}
    for ev in events:
        n = ev["substeps"]
        if "error" in ev:
            split["unresolved"] += n
            continue
        side = "automated" if ev["partner_automated"] else "sumo"
        if ev["replay_infeasible"]:
            split[side] += n
            key = f"{side}:{ev['row']}"
            rows[key] = rows.get(key, 0) + n
            key = f"{side}:{ev['role']}"
            roles[key] = roles.get(key, 0) + n
            if ev["partner_in_fallback"]:
                in_fallback += n
        else:
            split["unresolved"] += n
            nearest[side] += n
    return {
        "run": str(run_dir),
        "crossing_barrier": prm.crossing_barrier,
        "infeasible_substeps": int(rec.infeasible.sum()),
        "steps": len(events),
        "by_partner": split,
        "by_partner_and_row": dict(sorted(rows.items())),
        "by_partner_and_role": dict(sorted(roles.items())),
        "automated_partner_in_fallback": in_fallback,
        "unresolved_nearest": nearest,
        "events": events,
    }


def main(argv: list[str] | None = None) -> int:
    parser = argparse.ArgumentParser(description=__doc__.split("\n\n")[0])
    parser.add_argument("runs", nargs="+", type=Path)
    parser.add_argument("--events", action="store_true", help="print every infeasible step")
    args = parser.parse_args(argv)
    out = []
    for run in args.runs:
        r = partners(run)
        print(
            f"{r['run']} ({r['crossing_barrier']}): {r['infeasible_substeps']} infeasible "
            f"substeps in {r['steps']} steps; by partner {r['by_partner']}; "
            f"by row {r['by_partner_and_row']}; the ego's role {r['by_partner_and_role']}"
        )
        if args.events:
            for ev in r["events"]:
                print("   ", json.dumps(ev))
        if not args.events:
            r = {k: v for k, v in r.items() if k != "events"}
        out.append(r)
    print(json.dumps(out))
    return 0


if __name__ == "__main__":
    sys.exit(main())
