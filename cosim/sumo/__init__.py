"""SUMO through libsumo and sumolib: the bridge, departures, frames, the junction read from the net.

The only room that imports libsumo, traci or sumolib.
"""
