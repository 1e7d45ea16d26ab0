"""Only the run's own nodes: TLS with mutual authentication and the generated ACL.

Real Zenoh sessions on loopback (free ports, TLS), a real ``cosim router`` process
where the test needs one, and real ``cosim run --secure`` runs with fleet processes.
Nothing waits on a sleep: a check that something did *not* arrive waits for a
marker the same sender sends afterwards on the same link, which Zenoh delivers in
order (same priority, reliable), to callbacks that run in the receiving thread.
"""

from __future__ import annotations

import json
import socket
import subprocess
import sys
import threading
import time
from pathlib import Path

import numpy as np
import pytest
import zenoh

from cosim.bus import messages as msg
from cosim.bus.codecs import done_of_states
from cosim.bus.keys import Keys
from cosim.bus.security import (
    Security,
    SecurityError,
    access_control,
    admits_fleet,
    default_nodes,
    fleet_identity,
    make_certs,
    read_roster,
    secured,
)
from cosim.bus.session import Bus, BusConfig
from cosim.errors import BusError
from cosim.report.recorder import read_table
from cosim.runtime.fleet_node import FleetNode

ROOT = Path(__file__).resolve().parents[2]
WAIT_S = 30.0  # hard bound on any wait for a marker on the bus
CONNECT_TIMEOUT_MS = 3000  # a refused client gives up after this
RUN_TIMEOUT_S = 600  # hard bound on one `cosim run` process
RUN_S = "20"  # simulated seconds of the equivalence runs
FORGE_AT_STEP = 40  # the impostors strike once the world of this step is out
RUN = "sec-test"


def free_port() -> int:
    with socket.socket() as s:
        s.bind(("127.0.0.1", 0))
        return int(s.getsockname()[1])


@pytest.fixture(scope="module")
def certs(tmp_path_factory) -> Path:
    folder = tmp_path_factory.mktemp("certs")
    make_certs(folder, [*default_nodes(fleets=3), *(f"planner-J{i}" for i in (0, 1, 2, 9))])
    return folder


@pytest.fixture(scope="module")
def foreign_certs(tmp_path_factory) -> Path:
    folder = tmp_path_factory.mktemp("foreign")
    make_certs(folder, default_nodes(fleets=1))
    return folder


def node(certs: Path, name: str, *, listen=None, connect=(), mode="peer") -> Bus:
    config = BusConfig(
        mode=mode,
        listen=listen,
        connect=tuple(connect),
        extra={"connect/timeout_ms": str(CONNECT_TIMEOUT_MS)},
    )
    return Bus(secured(config, certs, name))


def raw_client(endpoint: str, **tls: str) -> zenoh.Config:
    conf = zenoh.Config()
    for key, value in {
        "mode": '"client"',
        "scouting/multicast/enabled": "false",
        "connect/endpoints": json.dumps([endpoint]),
        "connect/timeout_ms": str(CONNECT_TIMEOUT_MS),
        **{f"transport/link/tls/{k}": json.dumps(v) for k, v in tls.items()},
    }.items():
        conf.insert_json5(key, value)
    return conf


class Seen:
    """Keys received by callbacks that run in Zenoh's receiving thread (order kept)."""

    def __init__(self) -> None:
        self.keys: list[str] = []
        self.marker = threading.Event()

    def subscribe(self, bus: Bus, key: str, marker: str | None = None) -> None:
        def push(sample: zenoh.Sample) -> None:
            k = str(sample.key_expr)
            self.keys.append(k)
            if marker is not None and k == marker:
                self.marker.set()

        sub = bus.session.declare_subscriber(key, zenoh.handlers.Callback(push, indirect=False))
        bus._declared.append(sub)

    def serve_marker(self, bus: Bus, key: str) -> None:
        def reply(query: zenoh.Query) -> None:
            self.marker.set()
            query.reply(key, b"{}")

        q = bus.session.declare_queryable(key, zenoh.handlers.Callback(reply, indirect=False))
        bus._declared.append(q)


def world(keys: Keys, step: int) -> bytes:
    return msg.encode(
        msg.World(
            schema=msg.SCHEMA, run=keys.run, step=step, t=0.1 * step, ids=[], automated=b"",
            controlled=b"", X=b"", U=b"", movement=[], s=b"",
        )
    )  # fmt: skip


def end(run: str, step: int) -> bytes:
    return msg.encode(msg.RunEnd(schema=msg.SCHEMA, run=run, step=step, t=0.1 * step, reason="x"))


def done(keys: Keys, fleet: str, step: int) -> bytes:
    return msg.encode(done_of_states(keys.run, step, 0.1, fleet, []))


# --- the generated configuration ------------------------------------------------


def test_acl_gives_each_role_only_its_own_keys(certs) -> None:
    acl = access_control(read_roster(certs))
    assert acl["enabled"] and acl["default_permission"] == "deny"
    rules = {r["id"]: r for r in acl["rules"]}
    by_cn = {
        s["cert_common_names"][0]: [rules[r] for p in acl["policies"] if s["id"] in p["subjects"]
                                    for r in p["rules"]]
        for s in acl["subjects"]
    }  # fmt: skip

    def puts(cn: str) -> set[str]:
        return {
            k
            for r in by_cn[cn]
            if "put" in r["messages"] and r["flows"] == ["ingress"]
            for k in r["key_exprs"]
        }

    assert puts("sim:sim") == {
        "cosim/*/world", "cosim/*/vehicle/*/plan", "cosim/*/end", "cosim/*/watch",
        "cosim/*/planner/request",
    }  # fmt: skip
    assert puts("fleet:fleet-2") == {"cosim/*/fleet/fleet-2/**", "cosim/*/vehicle/*/state"}
    # a planner process: its own junction's answer, no plan of its own (the sim publishes
    # them), and its own token only
    assert puts("planner:planner-J1") == {"cosim/*/planner/J1/done"}
    tokens = {k for r in by_cn["planner:planner-J1"]
              if "liveliness_token" in r["messages"] and r["flows"] == ["ingress"]
              for k in r["key_exprs"]}  # fmt: skip
    assert tokens == {"cosim/*/alive/planner-J1"}
    assert puts("dashboard:dashboard") == set()
    assert puts("router:router") == {"**"}  # it applies the ACL to each of its clients


def test_a_node_refuses_plain_tcp_endpoints_and_foreign_files(certs, foreign_certs) -> None:
    with pytest.raises(SecurityError, match="not TLS"):
        secured(BusConfig(listen=("tcp/127.0.0.1:0",)), certs, "sim")
    with pytest.raises(SecurityError, match="missing"):
        secured(BusConfig(), certs, "fleet-9")
    mixed = certs.parent / "mixed"
    mixed.mkdir()
    for name in ("ca.crt", "roster.json"):
        (mixed / name).write_bytes((certs / name).read_bytes())
    for name in ("sim.crt", "sim.key"):
        (mixed / name).write_bytes((foreign_certs / name).read_bytes())
    with pytest.raises(SecurityError, match="not issued by"):
        Security(mixed, "sim").check()


def test_a_secure_node_refuses_the_low_latency_transport(certs, tmp_path) -> None:
    """Found by a run (msg20): `cosim run four_way --fleets 2 --secure DIR -c
    bench/zenoh_lowlatency.json5` died at the first fleet's token with zenoh-python's panic
    "there is no reactor running" from `session.info.links()`, which the sim calls to check
    the fleet's certificate; the same run without the file passed. The combination is now
    a clear error before any session opens, and the plain low-latency config stays valid."""
    low = tmp_path / "low.json5"
    low.write_text("{ transport: { unicast: { lowlatency: true, qos: { enabled: false } } } }")
    config = secured(BusConfig(listen=("tls/127.0.0.1:0",), config_file=low), certs, "sim")
    with pytest.raises(SecurityError, match=r"lowlatency = true .*low.json5.*expected a config"):
        config.to_zenoh()
    extra = {"transport/unicast/lowlatency": "true", "transport/unicast/qos/enabled": "false"}
    with pytest.raises(SecurityError, match="lowlatency"):
        secured(BusConfig(listen=("tls/127.0.0.1:0",), extra=extra), certs, "sim").to_zenoh()
    assert BusConfig(config_file=low).to_zenoh().get_json("transport/unicast/lowlatency") == "true"
    secured(BusConfig(listen=("tls/127.0.0.1:0",)), certs, "sim").to_zenoh()  # TLS alone: fine


# --- who can connect ----------------------------------------------------------------


@pytest.fixture(scope="module")
def router(certs):
    """A real `cosim router --secure` process; yields its endpoint."""
    endpoint = f"tls/127.0.0.1:{free_port()}"
    proc = subprocess.Popen(
        [sys.executable, "-m", "cosim", "router", "--secure", str(certs), "-l", endpoint,
         "--for", str(RUN_TIMEOUT_S)],
        cwd=ROOT, stdout=subprocess.PIPE, text=True,
    )  # fmt: skip
    try:
        assert "listening" in proc.stdout.readline()  # up before anyone connects
        yield endpoint
    finally:
        proc.terminate()
        proc.wait(timeout=30)


def test_a_client_without_a_certificate_cannot_connect(router, certs) -> None:
    with pytest.raises(zenoh.ZError, match="Unable to connect"):
        zenoh.open(raw_client("tcp" + router[3:]))  # plain TCP on the TLS port
    with pytest.raises(zenoh.ZError, match="Unable to connect"):  # TLS, trusts the CA, no cert
        zenoh.open(raw_client(router, root_ca_certificate=str(certs / "ca.crt")))
    with node(certs, "fleet-1", connect=[router], mode="client") as ok:  # the control
        assert [link.auth_identifier for link in ok.session.info.links()] == ["router:router"]


def test_a_certificate_from_another_authority_is_refused(router, certs, foreign_certs) -> None:
    foreign = {
        "root_ca_certificate": str(certs / "ca.crt"),  # it even trusts the run's CA
        "connect_certificate": str(foreign_certs / "fleet-1.crt"),
        "connect_private_key": str(foreign_certs / "fleet-1.key"),
    }
    with pytest.raises(zenoh.ZError, match="Unable to connect"):
        zenoh.open(raw_client(router, **foreign))
    with (  # nor does it trust ours
        pytest.raises(BusError, match="Unable to connect"),
        node(foreign_certs, "fleet-1", connect=[router], mode="client"),
    ):
        pass


# --- what each certificate may publish ---------------------------------------------


@pytest.fixture(params=["peer", "router"])
def sim_side(request, certs, router):
    """The sim's session: listening itself (peer) or a client of the router; yields
    (bus, endpoint and mode for the others)."""
    if request.param == "peer":
        endpoint = f"tls/127.0.0.1:{free_port()}"
        with node(certs, "sim", listen=(endpoint,)) as bus:
            yield bus, endpoint, "peer"
    else:
        with node(certs, "sim", connect=[router], mode="client") as bus:
            yield bus, router, "client"


def other(certs, name, endpoint, mode) -> Bus:
    listen = ("tls/127.0.0.1:0",) if mode == "peer" else None
    return node(certs, name, listen=listen, connect=[endpoint], mode=mode)


def test_a_dashboard_certificate_cannot_publish_answers_world_or_end(sim_side, certs) -> None:
    sim, endpoint, mode = sim_side
    keys = Keys(RUN)
    seen = Seen()
    for key in (keys.all_fleet_done, keys.world, keys.end):
        seen.subscribe(sim, key)
    seen.serve_marker(sim, keys.scenario)
    with other(certs, "dashboard", endpoint, mode) as dash:
        readable = Seen()
        # the sim's subscribers, before the dashboard's own on world would match its puts
        assert subscribed(dash, keys.fleet_done("fleet-1"), keys.world, keys.end)
        readable.subscribe(dash, keys.world, marker=keys.world)
        dash.put(keys.fleet_done("fleet-1"), done(keys, "fleet-1", 3))
        dash.put(keys.world, world(keys, 3))
        dash.put(keys.end, end(RUN, 4))
        # the marker: a query it may send, on the same link after the puts
        assert dash.fetch(keys.scenario, timeout=WAIT_S) == b"{}"
        assert seen.marker.is_set()
        assert seen.keys == []  # 0 accepted: dropped by Zenoh before the sim's callbacks
        sim.put(keys.world, world(keys, 5))  # and the dashboard can still read
        assert readable.marker.wait(WAIT_S)


def test_a_fleet_certificate_cannot_speak_for_another_fleet(sim_side, certs) -> None:
    sim, endpoint, mode = sim_side
    keys = Keys(RUN)
    seen = Seen()
    seen.subscribe(sim, keys.all_fleet_done, marker=keys.fleet_done("fleet-2"))
    seen.subscribe(sim, keys.world)
    tokens = sim.watch_liveliness(keys.all_alive)
    with other(certs, "fleet-2", endpoint, mode) as impostor:
        assert subscribed(
            impostor, keys.fleet_done("fleet-1"), keys.world, keys.fleet_done("fleet-2")
        )
        impostor.put(keys.fleet_done("fleet-1"), done(keys, "fleet-1", 3))
        impostor.put(keys.world, world(keys, 3))
        impostor.token(keys.alive("fleet-1"))  # announce itself as fleet-1
        impostor.token(keys.alive("fleet-2"))  # marker of the tokens
        impostor.put(keys.fleet_done("fleet-2"), done(keys, "fleet-2", 3))  # its own: allowed
        assert seen.marker.wait(WAIT_S)
        assert seen.keys == [keys.fleet_done("fleet-2")]
        alive = tokens.get(timeout=WAIT_S)
        assert alive == (keys.alive("fleet-2"), True)
        assert tokens.drain() == []  # no token of fleet-1 came before (or with) it
        # the sim's own look at the certificate behind a fleet name
        expected = {"peer": True, "client": None}[mode]  # through a router: the router's ACL
        assert fleet_identity(sim.session, "fleet-2") is expected
        assert fleet_identity(sim.session, "fleet-1") is (False if mode == "peer" else None)
        assert admits_fleet(sim, "fleet-2")
        assert admits_fleet(sim, "fleet-1") is (mode != "peer")


# --- the end message, and replays ----------------------------------------------------


class _NoFleet:
    """A fleet without vehicles: enough for a FleetNode's message checks."""

    vehicles: dict = {}  # noqa: RUF012 (read-only here)

    def warm_up(self) -> None:
        pass


def test_a_fleet_checks_end_like_every_message_and_rejects_replays() -> None:
    keys = Keys(RUN)
    with Bus(BusConfig(), inline=True) as bus:  # puts reach the inbox before they return
        fleet = FleetNode(bus, keys, "fleet-1", _NoFleet(), 0.1)  # type: ignore[arg-type]
        fleet.last_step = 40  # it has answered steps up to 40
        bus.put(keys.end, end("an-earlier-run", 200))  # recorded in an earlier run
        bus.put(keys.end, end(RUN, 12))  # an end from an earlier step of this run
        bus.put(keys.world, world(keys, 12))  # a world from an earlier step
        fleet.pump()
        assert fleet.ended is None
        assert fleet.rejected.as_dict() == {
            keys.end: {"foreign_run": 1, "stale": 1},
            keys.world: {"stale": 1},
        }
        bus.put(keys.end, end(RUN, 41))  # the sim's end after the last step
        fleet.pump()
        assert fleet.ended == "x"


# --- whole runs ---------------------------------------------------------------------


def cosim_run(out: Path, *args: str) -> subprocess.Popen:
    return subprocess.Popen(
        [sys.executable, "-m", "cosim", "run", "four_way", "--quiet", "--until", RUN_S,
         "--out", str(out), "--fleets", "2", *args],
        cwd=ROOT, stdout=subprocess.PIPE, stderr=subprocess.PIPE, text=True,
    )  # fmt: skip


def finished(proc: subprocess.Popen, out: Path) -> dict:
    _, err = proc.communicate(timeout=RUN_TIMEOUT_S)
    assert proc.returncode == 0, err[-3000:]
    return json.loads((out / "report.json").read_text())


def xy(run_dir: Path) -> tuple[np.ndarray, np.ndarray, list]:
    v = read_table(run_dir, "vehicles")
    return (
        v["x"].to_numpy(),
        v["y"].to_numpy(),
        list(zip(v["step"].to_pylist(), v["id"].to_pylist(), strict=True)),
    )


@pytest.fixture(scope="module")
def plain_run(tmp_path_factory) -> Path:
    out = tmp_path_factory.mktemp("plain") / "run"
    report = finished(cosim_run(out), out)
    assert report["vehicles"]["automated"] > 0
    return out


def subscribed(bus: Bus, *keys: str) -> bool:
    """Whether ``bus`` knows, within ``WAIT_S``, a subscriber of each of ``keys``: a put
    before it does reaches nobody, so a put the ACL must drop would be dropped anyway (the
    test could not fail) and one it must let through would be lost (it would fail)."""
    deadline = time.monotonic() + WAIT_S
    while time.monotonic() < deadline:
        if all(bus.publisher(k).matched for k in keys):
            return True
        time.sleep(0.02)
    return False


def routed(bus: Bus, key: str) -> bool:
    """Whether a query on ``key`` from ``bus`` gets a reply within ``WAIT_S``."""
    deadline = time.monotonic() + WAIT_S
    while time.monotonic() < deadline:
        if bus.fetch(key, timeout=1.0) is not None:
            return True
        time.sleep(0.2)
    return False


def wait_listening(endpoint: str) -> None:
    """Block until the TCP port under ``endpoint`` (``tls/HOST:PORT``) accepts connections.

    A node opened before the sim listens gives up after ``CONNECT_TIMEOUT_MS`` and never
    sees the run (CI: "published no world"), so the impostors wait for the port first."""
    host, port = endpoint.split("/", 1)[1].rsplit(":", 1)
    deadline = time.monotonic() + WAIT_S
    while time.monotonic() < deadline:
        try:
            with socket.create_connection((host, int(port)), timeout=1.0):
                return
        except OSError:
            time.sleep(0.05)
    raise AssertionError(f"nothing listened on {endpoint} within {WAIT_S} s")


def strike(certs: Path, endpoint: str, keys: Keys) -> None:
    """Forgeries during a secure run: a dashboard's answer, world and end, and a fleet
    certificate (fleet-3, not in the run) answering for vehicles of others and replaying."""
    wait_listening(endpoint)
    with (
        node(certs, "dashboard", listen=("tls/127.0.0.1:0",), connect=[endpoint]) as dash,
        node(certs, "fleet-3", listen=("tls/127.0.0.1:0",), connect=[endpoint]) as fleet3,
    ):
        worlds = dash.subscribe(keys.world)
        owned: list[str] = []
        while not owned:  # the first world with vehicles under control
            item = worlds.get(timeout=WAIT_S)
            assert item is not None, "the secure run published no world with controlled vehicles"
            got = msg.decode(msg.World, item[1])
            if got.step >= FORGE_AT_STEP:
                owned = [
                    vid for vid, c in zip(got.ids, msg.flags(got.controlled), strict=True) if c
                ]
        for _, payload in worlds.drain():  # the latest world: forge for the current step
            latest = msg.decode(msg.World, payload)
            now = [
                vid for vid, c in zip(latest.ids, msg.flags(latest.controlled), strict=True) if c
            ]
            if now:
                got, owned = latest, now
        # A reply from the sim's queryable over fleet-3's own session: its link is up and the
        # sim's subscriptions are known there, so the forged puts below are routed, not dropped
        # for want of a subscriber (they were, once, on a loaded CI machine). A query with no
        # route yet ends at once with no reply, so it is asked again until the deadline.
        assert routed(fleet3, keys.scenario), f"fleet-3 reached no sim within {WAIT_S} s"
        k = got.step
        taken = []
        for vid in owned:
            i = got.ids.index(vid)
            x, y, psi = msg.floats(got.X, msg.N_STATE)[i, :3].tolist()
            state = msg.VehicleState(
                schema=msg.SCHEMA, run=keys.run, step=k, t=got.t + 0.1, id=vid, fleet="fleet-3",
                X=[x, y, psi, 0.0, 0.0, 0.0], U=[0.0, 0.0], udot=[0.0, 0.0], plan_revision=0,
                reference=[x, y], error=[0.0, 0.0, 0.0], filter=msg.FilterStats(), nr_us=0.0,
                qp_us=0.0,
            )  # fmt: skip
            taken.append(state)
        forged = done_of_states(keys.run, k, got.t + 0.1, "fleet-3", taken)
        fleet3.put(keys.fleet_done("fleet-3"), msg.encode(forged))  # vehicles it was not given
        fleet3.put(keys.fleet_done("fleet-3"), done(keys, "fleet-3", k - 10))  # a replay
        fleet3.put(keys.fleet_done("fleet-1"), done(keys, "fleet-1", k + 1))  # ACL: dropped
        dash.put(keys.fleet_done("fleet-1"), done(keys, "fleet-1", k + 1))  # ACL: dropped
        dash.put(keys.world, world(keys, k + 1))  # ACL: dropped (an empty world)
        dash.put(keys.end, end(keys.run, k + 1))  # ACL: dropped (would stop every fleet)
        assert dash.fetch(keys.scenario, timeout=WAIT_S) is not None  # after the puts


@pytest.mark.slow
def test_a_secure_run_with_impostors_gives_the_plain_trajectories(plain_run, certs, tmp_path):
    out = tmp_path / "secure"
    endpoint = f"tls/127.0.0.1:{free_port()}"
    keys = Keys(RUN + "-run")
    proc = cosim_run(out, "--secure", str(certs), "--run", keys.run, "-l", endpoint)
    try:
        strike(certs, endpoint, keys)
    except BaseException:
        proc.kill()
        raise
    report = finished(proc, out)
    xa, ya, ka = xy(plain_run)
    xb, yb, kb = xy(out)
    assert ka == kb
    assert np.array_equal(xa, xb) and np.array_equal(ya, yb)  # exactly
    rejected = report["rejected_messages"]["sim"]
    assert set(rejected) == {keys.fleet_done("fleet-3")}  # nothing of the dropped ones
    assert sum(rejected[keys.fleet_done("fleet-3")].values()) >= 2
    assert report["timing"]["deadline_misses"] == 0
    for fleet in ("fleet-1", "fleet-2"):  # neither took the forged end
        log = (out / "fleets" / f"{fleet}.log").read_text()
        assert f"ended (complete); {int(float(RUN_S) * 10)} steps answered" in log


# --- planner processes in a secure run ----------------------------------------------
PLANNER_SCENARIO = "corridor3"  # three junctions, one planner process each
PLANNER_RUN_S = "40"  # simulated seconds: the first vehicles reach J1 (a junction handover)


def corridor_run(out: Path, *args: str) -> subprocess.Popen:
    return subprocess.Popen(
        [sys.executable, "-m", "cosim", "run", PLANNER_SCENARIO, "--quiet", "--until",
         PLANNER_RUN_S,
         "--out", str(out), *args],
        cwd=ROOT, stdout=subprocess.PIPE, stderr=subprocess.PIPE, text=True,
    )  # fmt: skip


def forged_plan(real: bytes) -> bytes:
    """``real`` (a plan heard on the bus) moved 3 m sideways with a revision no genuine
    plan reaches: a fleet that took it would steer its vehicle off the lane."""
    m = msg.decode(msg.Plan, real)
    coefficients = list(m.path_coefficients)
    n = len(m.path_breaks) - 1
    for i in range(n):  # the constant term of each piece's y: [3][i][1] of (4, n, 2)
        coefficients[(3 * n + i) * 2 + 1] += 3.0
    return msg.encode(
        msg.Plan(
            schema=m.schema, run=m.run, step=m.step, t=m.t, id=m.id, revision=m.revision + 1000,
            status=m.status, arrival_time=m.arrival_time, path_breaks=m.path_breaks,
            path_coefficients=coefficients, profile_breaks=m.profile_breaks,
            profile_coefficients=m.profile_coefficients,
        )
    )  # fmt: skip


def strike_plans(certs: Path, endpoint: str, keys: Keys) -> None:
    """Forged plans during a secure run with planner processes: on vehicle/<id>/plan from
    a fleet's, a dashboard's and a planner's certificate (the ACL admits only the sim),
    an answer for J0 from J1's certificate (the ACL: only planner-J0), and an answer with
    the forged plan from planner-J9's, a junction the run does not control (the sim)."""
    listen = ("tls/127.0.0.1:0",)
    with (
        node(certs, "dashboard", listen=listen, connect=[endpoint]) as dash,
        node(certs, "fleet-3", listen=listen, connect=[endpoint]) as fleet3,
        node(certs, "planner-J1", listen=listen, connect=[endpoint]) as j1,
        node(certs, "planner-J9", listen=listen, connect=[endpoint]) as j9,
    ):
        plans = dash.subscribe(keys.all_plans)
        real: tuple[str, bytes] | None = None
        while real is None or msg.decode(msg.Plan, real[1]).step < FORGE_AT_STEP:
            item = plans.get(timeout=RUN_TIMEOUT_S)  # plans come with joins, seconds apart
            assert item is not None, "the secure run published no plan"
            real = item
        vid = msg.decode(msg.Plan, real[1]).id
        forged = forged_plan(real[1])
        step = msg.decode(msg.Plan, real[1]).step

        def answer(junction: str) -> bytes:
            revision = msg.decode(msg.Plan, forged).revision
            return msg.encode(
                msg.PlannerDone(
                    schema=msg.SCHEMA, run=keys.run, step=step + 1, t=0.1 * (step + 1),
                    junction=junction, revisions={vid: revision}, plans=[forged],
                )
            )  # fmt: skip

        for session in (fleet3, dash, j1, j9):
            # a reply from the sim: the link is up and the subscriptions are known there
            assert session.fetch(keys.scenario, timeout=WAIT_S) is not None
        fleet3.put(keys.plan(vid), forged)  # ACL: dropped
        dash.put(keys.plan(vid), forged)  # ACL: dropped
        j9.put(keys.plan(vid), forged)  # ACL: dropped (planners send plans to the sim only)
        j1.put(keys.planner_done("J0"), answer("J0"))  # ACL: dropped (J1's certificate)
        j9.put(keys.planner_done("J9"), answer("J9"))  # to the sim: not a junction of the run
        for session in (fleet3, dash, j1, j9):
            assert session.fetch(keys.scenario, timeout=WAIT_S) is not None  # after the puts


@pytest.mark.slow
def test_a_secure_run_with_planner_processes_gives_the_embedded_trajectories(certs, tmp_path):
    """corridor3 with its three planners and two fleets as processes, TLS and the ACL, and
    forged plans from wrong certificates meanwhile: the embedded run's trajectories
    exactly; what the ACL drops never reaches the sim, what reaches it is counted.

    The control (2026-12-20, once, by hand): the same forged plan put from a session
    without a certificate into the same run on a plain bus was taken by the fleets, and
    the positions differed from the embedded run's by up to 29.9 m."""
    plain = tmp_path / "embedded"
    embedded = corridor_run(plain)
    out = tmp_path / "secure"
    endpoint = f"tls/127.0.0.1:{free_port()}"
    keys = Keys(RUN + "-planners")
    args = ("--planners", "spawn", "--fleets", "2", "--deadline", "30")
    proc = corridor_run(out, *args, "--secure", str(certs), "--run", keys.run, "-l", endpoint)
    try:
        strike_plans(certs, endpoint, keys)
    except BaseException:
        proc.kill()
        embedded.kill()
        raise
    report = finished(proc, out)
    finished(embedded, plain)
    xa, ya, ka = xy(plain)
    xb, yb, kb = xy(out)
    assert ka == kb
    assert np.array_equal(xa, xb) and np.array_equal(ya, yb)  # exactly
    rejected = report["rejected_messages"]
    assert rejected["sim"] == {}
    assert rejected["sim-planners"] == {keys.planner_done("J9"): {"unknown_junction": 1}}
    assert report["timing"]["deadline_misses"] == 0
    steps = int(float(PLANNER_RUN_S) * 10)
    for junction in ("J0", "J1", "J2"):  # each took only the sim's requests, no takeover
        log = (out / "planners" / f"{junction}.log").read_text()
        assert f"ended (complete); {steps} steps planned" in log, log[-2000:]
    events = read_table(out, "events")["kind"].to_pylist()
    assert "planner_takeover" not in events
    assert events.count("junction") >= 1  # a vehicle went from one process's junction on


# --- the dashboard's web server -------------------------------------------------------


def listening_on(port: int) -> set[str]:
    """Local addresses with a TCP socket listening on ``port`` (``/proc/net/tcp``)."""
    out = set()
    for table in ("/proc/net/tcp", "/proc/net/tcp6"):
        for line in Path(table).read_text().splitlines()[1:]:
            local, state = line.split()[1], line.split()[3]
            address, hexport = local.rsplit(":", 1)
            if state == "0A" and int(hexport, 16) == port:
                out.add(address)
    return out


@pytest.mark.slow
@pytest.mark.parametrize(
    ("args", "address"), [((), "0100007F"), (("--host", "127.0.0.2"), "0200007F")]
)
def test_the_dashboard_listens_on_loopback_unless_asked(plain_run, args, address) -> None:
    proc = subprocess.Popen(
        [sys.executable, "-m", "cosim", "dashboard", "--replay", str(plain_run), "--port", "0",
         "--for", str(RUN_TIMEOUT_S), *args],
        cwd=ROOT, stdout=subprocess.PIPE, text=True,
    )  # fmt: skip
    try:
        line = proc.stdout.readline()  # printed once the server is bound
        port = int(line.rsplit(":", 1)[1].strip().rstrip("/"))
        assert listening_on(port) == {address}  # 127.0.0.1 (or what was asked), nothing else
    finally:
        proc.terminate()
        proc.wait(timeout=30)
