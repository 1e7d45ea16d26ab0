"""A fleet's step: NR tracker, safety filter and plants of its vehicles; neither bus nor SUMO."""
