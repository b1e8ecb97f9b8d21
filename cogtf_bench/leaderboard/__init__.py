"""CARLA leaderboard 1.0 as plain Python: the infractions, the route criteria and the scoring.

``infractions`` (keys, penalties, labels: declared once) < ``scoring`` (route records, global
aggregation, the results file) < ``criteria`` (the rules, fed once per step, reading the map
through world/route_map.py). Each module keeps its own layer (docs/design.md §2), so this file
imports nothing.
"""
