"""``scenario.toml``: loading, validation and the resolved configuration of a run."""
