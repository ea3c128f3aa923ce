"""Constants every scenario table shares."""

AXES = ("p", "q", "r")

#: Longest flight, and so the latest time anything in a scenario can happen.
MAX_DURATION_S = 3600.0
