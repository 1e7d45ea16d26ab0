"""Counters of rejected messages: per key and reason, logged once per kind."""

from __future__ import annotations

import logging
from collections import Counter

log = logging.getLogger(__name__)


def key_class(key: str) -> str:
    """The key with its vehicle/node chunk generalised (``.../vehicle/*/state``)."""
    parts = key.split("/")
    for i, part in enumerate(parts[:-1]):
        if part in ("vehicle", "alive") and i + 1 < len(parts):
            parts[i + 1] = "*"
    return "/".join(parts)


class RejectCounter:
    """Counts rejected messages of one node.

    Parameters
    ----------
    node : str
        Name used in log lines.
    """

    def __init__(self, node: str) -> None:
        self.node = node
        self.counts: Counter[tuple[str, str]] = Counter()

    def count(self, key: str, reason: str, detail: object = None) -> None:
        """Count one rejection; log the first of each (key class, reason)."""
        kind = (key_class(key), reason)
        if kind not in self.counts:
            log.warning(
                "%s: rejected a message on %s (%s)%s; further ones are counted, not logged",
                self.node,
                key,
                reason,
                f": {detail}" if detail is not None else "",
            )
        self.counts[kind] += 1

    @property
    def total(self) -> int:
        return sum(self.counts.values())

    def as_dict(self) -> dict[str, dict[str, int]]:
        """``{key class: {reason: count}}``."""
        out: dict[str, dict[str, int]] = {}
        for (key, reason), n in sorted(self.counts.items()):
            out.setdefault(key, {})[reason] = n
        return out
