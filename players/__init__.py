"""Ready players, one Python module each (a goalie, keepaway roles, ...).

A player module builds a root Action from the skills package; simulators and real robots
run it through an actionkit Brain.
"""

__all__: list[str] = []
