"""The Zenoh bus: session, key expressions, typed messages, reject counting, step trace.

The only room that imports zenoh.
"""
