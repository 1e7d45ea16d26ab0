"""The run folder offline: recorder, report.json, report.html, summary, comparison.

Imports neither libsumo nor zenoh, so reports are built on any machine.
"""
