"""Everything of the co-simulation that touches the outside world, one room per role.

``sumo`` (libsumo, sumolib), ``bus`` (zenoh, messages), ``control`` (a fleet's step),
``safety`` (the safety rule's geometry), ``scenario`` (scenario.toml), ``runtime``
(the nodes and the launcher), ``report`` (record, report, HTML; offline) and ``cli``
(the commands). ``docs/architecture.md`` has the map and the import rules.
"""
