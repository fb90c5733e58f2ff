"""Simulators implementing the robot contract of ``skills``.

Will hold ``field2d`` (a fast, deterministic pymunk field), ``mujoco`` (full physics with
a legged robot), a lossy radio and the game runner that writes traces.
"""

__all__: list[str] = []
