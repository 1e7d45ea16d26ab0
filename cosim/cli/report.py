"""``cosim report RUN_DIR``: (re)build ``report.json`` and ``report.html`` of a run folder.

Everything comes from the folder alone: the scenario from ``config.json``, the
manifest, the Parquet record and SUMO's outputs. A partial run (manifest
``complete = false``) gets a report marked ``"complete": false`` (it does not
pass). Exit codes: 0 the report was written (whether the run passed is in it and
printed), 2 the path is not a run folder or its config is invalid, 1 building the
report failed.
"""

from __future__ import annotations

import argparse
import logging
import sys
from pathlib import Path

from cosim.cli.exit_codes import BAD_INPUT_ERRORS, ExitCode
from cosim.errors import CosimError
from cosim.report.builder import RULES, rebuild_report
from cosim.report.run_folder import write_report
from cosim.report.summary import summary_text

log = logging.getLogger(__name__)


def add_parser(sub: argparse._SubParsersAction, name: str) -> None:
    p = sub.add_parser(
        name,
        help="(re)build report.json and report.html of a run folder",
        description=__doc__,
        formatter_class=argparse.RawDescriptionHelpFormatter,
    )
    p.add_argument("run_dirs", nargs="+", type=Path, metavar="RUN_DIR", help="run folder(s)")
    p.add_argument("--no-html", action="store_true", help="write report.json only")
    p.add_argument("--quiet", action="store_true", help="print only the written paths")
    p.add_argument(
        "--rule",
        choices=RULES,
        default="relation",
        help="what PASS is judged by: the pair relations (default) or any pair within "
        "d_min; report.json holds both verdicts (docs/reports.md)",
    )


def build(run_dir: Path, html: bool = True, rule: str = "relation") -> tuple[dict, list[Path]]:
    """Rebuild and write the report files of ``run_dir``; returns the report and paths."""
    report = rebuild_report(run_dir, rule=rule)
    paths = [write_report(run_dir, report)]
    if html:
        from cosim.report.html import write_html

        paths.append(write_html(run_dir, report))
    return report, paths


def run(args: argparse.Namespace) -> ExitCode:
    # one bad folder does not stop the others: the worst outcome is the exit code
    code = ExitCode.OK
    for run_dir in args.run_dirs:
        try:
            report, paths = build(run_dir, html=not args.no_html, rule=args.rule)
        except BAD_INPUT_ERRORS as exc:
            print(f"cosim report: {exc}", file=sys.stderr)
            code = max(code, ExitCode.BAD_INPUT)
            continue
        except (CosimError, OSError, ValueError, KeyError) as exc:
            log.debug("report of %s failed", run_dir, exc_info=True)
            print(f"cosim report: {run_dir}: building the report failed: {exc}", file=sys.stderr)
            code = max(code, ExitCode.FAILED)
            continue
        if not args.quiet:
            print(summary_text(report))
            if not report["complete"]:
                print(f"   (partial run: manifest of {run_dir} says complete = false)")
        for path in paths:
            print(f"wrote {path}")
    return code
