"""Soccer skill packs built on actionkit, and the robot contract they use.

Will hold the percept/command contract, the robot-side world model and the chapter 4
skills of the rUNSWift 2004 report (ApproachingBall, GrabBall, TurnKick, keepaway roles).
"""

__all__: list[str] = []
