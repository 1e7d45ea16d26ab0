"""The command lines of the fleet and planner processes a run spawns."""

from __future__ import annotations

from pathlib import Path

from cosim.bus.config import BusConfig
from cosim.runtime.launcher import fleet_process_command, planner_process_command


def test_spawned_nodes_get_the_sims_zenoh_file_and_their_own_endpoints(tmp_path: Path) -> None:
    """The sim's ``-c FILE`` (e.g. ``transport/unicast/lowlatency``, which only helps on
    both ends of a link) goes to the fleets and planners it spawns; their own flags still
    connect them to the sim's endpoint and listen on a free port (flags override the file)."""
    conf = tmp_path / "zenoh.json5"
    conf.write_text("{ transport: { unicast: { lowlatency: true, qos: { enabled: false } } } }")
    config = BusConfig(listen=("tcp/127.0.0.1:7447",), config_file=conf)
    for cmd in (
        fleet_process_command("r1", config, "fleet-1"),
        planner_process_command("r1", config, "C"),
    ):
        assert cmd[cmd.index("-c") + 1] == str(conf.resolve())
        assert cmd[cmd.index("-e") + 1] == "tcp/127.0.0.1:7447"
        assert cmd[cmd.index("-l") + 1] == "tcp/127.0.0.1:0"
    plain = BusConfig(listen=("tcp/127.0.0.1:7447",))
    assert "-c" not in fleet_process_command("r1", plain, "fleet-1")
    assert "-c" not in planner_process_command("r1", plain, "C")
