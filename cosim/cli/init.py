"""``cosim init PATH``: write a commented ``scenario.toml`` for a folder of SUMO files.

Names the files found (the folder's ``.sumocfg``, ``.net.xml`` and ``.rou.xml``), the
junctions that join three or more roads (the first is chosen: change it if another is
meant), the vTypes of the demand, and quotes every other key with its default, commented
out. Exit codes: 0 written, 2 bad input (no such folder, no network, a scenario.toml
already there without ``--force``).
"""

from __future__ import annotations

import argparse
import sys
from pathlib import Path

from cosim.cli.exit_codes import ExitCode
from cosim.scenario import sumo_files
from cosim.scenario.loader import SCENARIO_FILE, SCHEMA, defaults_text


def add_parser(sub: argparse._SubParsersAction, name: str) -> None:
    p = sub.add_parser(
        name, help="write a commented scenario.toml for a folder of SUMO files", description=__doc__
    )
    p.add_argument("folder", type=Path, help="folder with the .net.xml and .rou.xml (or .sumocfg)")
    p.add_argument("--force", action="store_true", help="overwrite an existing scenario.toml")


def _one(folder: Path, pattern: str) -> tuple[Path | None, str]:
    found = sorted(folder.glob(pattern))
    if len(found) == 1:
        return found[0], ""
    if not found:
        return None, f"no {pattern} found"
    return found[0], f"{len(found)} {pattern} found ({', '.join(p.name for p in found)}): choose"


def scenario_text(folder: Path) -> str:
    """The commented ``scenario.toml`` of ``folder`` (raises ``sumo_files.XmlError``)."""
    sumocfg, cfg_note = _one(folder, "*.sumocfg")
    options = sumo_files.sumocfg_options(sumocfg) if sumocfg else {}
    base = sumocfg.parent if sumocfg else folder

    def named(option: str, pattern: str) -> tuple[Path | None, str]:
        values = [v.strip() for v in options.get(option, "").split(",") if v.strip()]
        if values:
            note = "" if len(values) == 1 else f"the sumocfg names {len(values)}: choose"
            return (base / values[0]).resolve(), note
        return _one(folder, pattern)

    net, net_note = named("net-file", "*.net.xml")
    routes, rou_note = named("route-files", "*.rou.xml")
    if net is None or not net.is_file():
        raise sumo_files.XmlError(f"{folder}: no network (.net.xml) found: expected one")
    junctions = [j for j in sumo_files.junctions(net) if j.is_crossing]
    vtypes: list[str] = []
    if routes is not None and routes.is_file():
        vtypes = [el.get("id", "") for el in sumo_files.iter_elements(routes, ("vType",))]

    def rel(path: Path | None) -> str:
        if path is None:
            return ""
        try:
            return str(path.resolve().relative_to(folder.resolve()))
        except ValueError:
            return str(path.resolve())

    lines = [
        f"# {SCENARIO_FILE} written by `cosim init` for {folder.name}. Every key left out takes",
        "# its default (quoted, commented out, at the end; docs/your_network.md).",
        f"# Check it with `cosim check {folder}`, run it with `cosim run {folder}`.",
        f'schema = "{SCHEMA}"',
        f'name = "{folder.name}"',
        'description = ""',
        "",
        "[files]                         # paths relative to this folder",
    ]
    if sumocfg:
        lines.append(f'sumocfg = "{rel(sumocfg)}"' + (f"   # {cfg_note}" if cfg_note else ""))
    else:
        lines.append('sumocfg = ""                    # no .sumocfg: SUMO gets -n NET -r ROUTES')
    lines.append(f'net = "{rel(net)}"' + (f"   # {net_note}" if net_note else ""))
    lines.append(f'routes = "{rel(routes)}"' + (f"   # {rou_note}" if rou_note else ""))
    automated = "automated" if "automated" in vtypes or not vtypes else vtypes[0]
    lines += [
        "",
        "[vehicles]",
        f'automated_types = ["{automated}"]   # vTypes of the demand: '
        f"{', '.join(vtypes) or 'none found'}; all others are SUMO-driven",
        "",
        "[control_zone]",
    ]
    listing = ", ".join(f"{j.id} ({j.type}, {j.roads} roads)" for j in junctions)
    if junctions:
        choose = "" if len(junctions) == 1 else " (the first: choose)"
        lines.append(f'junction = "{junctions[0].id}"{choose}')
        lines.append(f"# junctions joining three or more roads: {listing}")
    else:
        lines.append('# junction = ""   # no junction joins three or more roads: name one')
    sections = _sections(defaults_text())
    lines += [_commented(line) for line in sections.pop("control_zone", [])]
    sections.pop("vehicles", None)  # written above
    sections.pop("", None)  # the file's header and schema
    lines += ["", "# --- defaults of every other key (uncomment a line to change it) ---"]
    for name, body in sections.items():
        lines += [f"# [{name}]", *(_commented(line) for line in body)]
    return "\n".join(lines) + "\n"


def _sections(text: str) -> dict[str, list[str]]:
    """Lines of each ``[table]`` of a TOML text (the header's under ""), blank lines dropped."""
    out: dict[str, list[str]] = {"": []}
    current = ""
    for line in text.splitlines():
        if line.startswith("["):
            current = line[1 : line.index("]")]
            out[current] = []
        elif line.strip():
            out[current].append(line)
    return out


def _commented(line: str) -> str:
    return line if line.startswith("#") else f"# {line}"


def run(args: argparse.Namespace) -> ExitCode:
    folder: Path = args.folder
    target = folder / SCENARIO_FILE
    if not folder.is_dir():
        print(
            f"cosim init: {folder}: no such folder (expected a folder of SUMO files)",
            file=sys.stderr,
        )
        return ExitCode.BAD_INPUT
    if target.exists() and not args.force:
        print(
            f"cosim init: {target}: exists (expected a folder without one, or --force)",
            file=sys.stderr,
        )
        return ExitCode.BAD_INPUT
    try:
        text = scenario_text(folder)
    except sumo_files.XmlError as exc:
        print(f"cosim init: {exc}", file=sys.stderr)
        return ExitCode.BAD_INPUT
    target.write_text(text, encoding="utf-8")
    print(f"wrote {target}")
    return ExitCode.OK
