"""Would inlining the predictor's callees be exact? A measured answer, not a change.

    python bench/predictor_inline.py [--vehicles 20000] [--repeats 5]

``tracker/_kernel_core.py`` compiles the Euler predictor (``predict_one``) with numba's
``fastmath`` flags ``contract, reassoc, arcp, nsz`` and calls ``_fj`` (the dynamic
bicycle's right-hand side and its 17 Jacobian entries) once per Euler step, not
inlined (a 23-value tuple through memory, no invariant hoisted across the call). This
compiles two private copies of the module from its source text, as it is and with
``_blend``, ``_rotate``, ``_fj``, ``_f``, ``_xdot`` and ``_smoothstep`` inlined at
numba's level (``inline="always"``), and on the same random states compares the NR
rates (``nominal``: every law, full and frozen sensitivities) and the RK4 step
(``limit_advance``) bit for bit, then times both (CPU time, median of the repeats,
the two alternated). With the flags the inlined code may contract and reassociate
across the former call boundary, so its last bits differ: not taken (issue 20, "exact
results or the change is not taken").
"""

from __future__ import annotations

import argparse
import importlib.util
import os
import sys
import tempfile
import time
from pathlib import Path

import numpy as np

ROOT = Path(__file__).resolve().parent.parent
sys.path.insert(0, str(ROOT))

from tracker.params import BicycleParams, InputLimits, TrackerParams  # noqa: E402

INLINED = ("_blend", "_rotate", "_fj", "_f", "_xdot", "_smoothstep")
DECORATOR = '@njit(cache=True, error_model="numpy", fastmath=FASTMATH)\ndef {}('


def variant(inline: bool, folder: Path):  # type: ignore[no-untyped-def]
    """A private copy of ``tracker._kernel_core`` (not cached, its own module name)."""
    src = (ROOT / "tracker" / "_kernel_core.py").read_text()
    src = src.replace("from tracker import _numba_cache\n", "").replace(
        "_numba_cache.install()", ""
    )
    if inline:
        for name in INLINED:
            old = DECORATOR.format(name)
            assert old in src, name
            src = src.replace(old, old.replace("FASTMATH)", 'FASTMATH, inline="always")'))
    src = src.replace("cache=True", "cache=False")
    name = f"kc_{'inline' if inline else 'asis'}"
    path = folder / f"{name}.py"
    path.write_text(src)
    spec = importlib.util.spec_from_file_location(name, path)
    assert spec is not None and spec.loader is not None
    mod = importlib.util.module_from_spec(spec)
    spec.loader.exec_module(mod)
    return mod


def states(n: int, seed: int = 1):  # type: ignore[no-untyped-def]
    rng = np.random.default_rng(seed)
    X = np.zeros((n, 6))
    X[:, 0] = rng.uniform(-100, 100, n)
    X[:, 1] = rng.uniform(-100, 100, n)
    X[:, 2] = rng.uniform(-4, 4, n)
    slow = rng.random(n) < 0.2  # some below the blend speeds (kinematic branch)
    X[:, 3] = np.where(slow, rng.uniform(0, 2.5, n), rng.uniform(0, 20, n))
    X[:, 4] = rng.normal(0, 0.3, n)
    X[:, 5] = rng.normal(0, 0.3, n)
    U = np.column_stack([rng.uniform(-6, 3, n), rng.uniform(-0.6, 0.6, n)])
    R = X[:, :2] + rng.normal(0, 3, (n, 2))
    Rd = rng.normal(0, 8, (n, 2))
    Ud = rng.normal(0, 3, (n, 2))
    return X, U, R, Rd, Ud


def main(argv: list[str] | None = None) -> int:
    ap = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    ap.add_argument("--vehicles", type=int, default=20000)
    ap.add_argument("--repeats", type=int, default=5)
    args = ap.parse_args(argv)
    print(f"load average at start: {os.getloadavg()}")
    P, LIM = BicycleParams().vector(), InputLimits().vector()
    tp = TrackerParams(horizon=0.3, predictor_step=0.01)  # the shipped scenarios' predictor
    TP, n_pred = tp.vector(), tp.n_predictor_steps
    X, U, R, Rd, Ud = states(args.vehicles)
    with tempfile.TemporaryDirectory(prefix="predictor_inline_") as tmp:
        mods = {"as is": variant(False, Path(tmp)), "inlined": variant(True, Path(tmp))}
        differ = 0
        for law in (0, 1, 2):
            for frozen in (False, True):
                out = {}
                for name, m in mods.items():
                    phi = np.empty((args.vehicles, 2))
                    m.nominal(X, U, R, Rd, P, TP, LIM, law, n_pred, frozen, 3, 0.01, phi)
                    out[name] = phi
                a, b = out["as is"], out["inlined"]
                n_diff = int((a.view(np.int64) != b.view(np.int64)).any(axis=1).sum())
                differ += n_diff
                print(
                    f"nominal, law {law}, {'frozen' if frozen else 'full'}: {n_diff} of "
                    f"{args.vehicles} rates differ, largest |difference| "
                    f"{float(np.abs(a - b).max()):.3g}"
                )
        adv = {}
        for name, m in mods.items():
            x, u, ud = X.copy(), U.copy(), Ud.copy()
            m.limit_advance(x, u, ud, P, LIM, 0.01)
            adv[name] = x
        a, b = adv["as is"], adv["inlined"]
        n_diff = int((a.view(np.int64) != b.view(np.int64)).any(axis=1).sum())
        differ += n_diff
        print(f"RK4 step: {n_diff} of {args.vehicles} states differ")
        times: dict[str, dict[str, list[float]]] = {n: {"nr": [], "rk4": []} for n in mods}
        phi = np.empty((args.vehicles, 2))
        for _ in range(args.repeats):
            for name, m in mods.items():
                t0 = time.process_time()
                m.nominal(X, U, R, Rd, P, TP, LIM, 1, n_pred, False, 3, 0.01, phi)
                times[name]["nr"].append(time.process_time() - t0)
                x, u, ud = X.copy(), U.copy(), Ud.copy()
                t0 = time.process_time()
                m.limit_advance(x, u, ud, P, LIM, 0.01)
                times[name]["rk4"].append(time.process_time() - t0)
        print("CPU us per vehicle (compensated law, full sensitivity, T = 0.3 s, 30 Euler steps):")
        for name, t in times.items():
            print(
                f"  {name:8s} NR rate {np.median(t['nr']) / args.vehicles * 1e6:6.3f}   "
                f"RK4 step {np.median(t['rk4']) / args.vehicles * 1e6:6.3f}"
            )
    print(f"exact: {'yes' if differ == 0 else 'no'}; load average at end: {os.getloadavg()}")
    return 0


if __name__ == "__main__":
    raise SystemExit(main())
