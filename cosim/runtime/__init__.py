"""The nodes of a run (sim, planner, fleet, watch feed) and the launcher that wires them."""
