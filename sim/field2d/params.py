"""Numbers of the 2D field's physics: walk traction and slip, holding, kicks, ball and walls.

The numbers every simulator shares are read here too, as ``P.*``: the field and the ball
from ``sim.field``, the ERS-7's body, camera, sensors and head from ``sim.ers7``. Where a
number comes from the seed (``seeds/001``) the section is cited; the rest are our
estimates for a Sony ERS-7 on the 2004 legged-league carpet, chosen so behaviours tuned
here behave plausibly on a robot.
"""

from __future__ import annotations

import math

from skills.kick import GOOD_STEPS as _SEED_GOOD_STEPS

from ..ers7 import BALL_RANGE as BALL_RANGE  # read by field2d's modules as P.*
from ..ers7 import BLUR_MISS as BLUR_MISS
from ..ers7 import BLUR_ONSET as BLUR_ONSET
from ..ers7 import BODY_LENGTH as BODY_LENGTH
from ..ers7 import BODY_MASS as BODY_MASS
from ..ers7 import BODY_WIDTH as BODY_WIDTH
from ..ers7 import CAMERA_FORWARD as CAMERA_FORWARD
from ..ers7 import CAMERA_HEIGHT as CAMERA_HEIGHT
from ..ers7 import CHIN_BLIND_RANGE as CHIN_BLIND_RANGE
from ..ers7 import CHIN_BLIND_TILT as CHIN_BLIND_TILT
from ..ers7 import DIST_SD as DIST_SD
from ..ers7 import GOAL_RAYS as GOAL_RAYS
from ..ers7 import GOAL_SIGHT as GOAL_SIGHT
from ..ers7 import GRAB_MOUTH_MIN as GRAB_MOUTH_MIN
from ..ers7 import GRAB_TILT as GRAB_TILT
from ..ers7 import HEAD_SPEED as HEAD_SPEED
from ..ers7 import HEADING_SD as HEADING_SD
from ..ers7 import HFOV as HFOV
from ..ers7 import HOLD_TILT as HOLD_TILT
from ..ers7 import IR_RANGE as IR_RANGE
from ..ers7 import IR_SD as IR_SD
from ..ers7 import MISS_BASE as MISS_BASE
from ..ers7 import MISS_PER_METRE as MISS_PER_METRE
from ..ers7 import MOUTH_SPEED as MOUTH_SPEED
from ..ers7 import POSE_ERROR_KEEP as POSE_ERROR_KEEP
from ..ers7 import POSE_SD_THETA as POSE_SD_THETA
from ..ers7 import POSE_SD_XY as POSE_SD_XY
from ..ers7 import ROBOT_RANGE as ROBOT_RANGE
from ..ers7 import VFOV as VFOV
from ..field import BALL_MASS as BALL_MASS
from ..field import BALL_RADIUS as BALL_RADIUS
from ..field import FieldSpec as FieldSpec

# ----- timing ----------------------------------------------------------------------------
SUBSTEPS = 10  # physics substeps per frame (300 Hz): a 3 m/s ball moves 1 cm per substep
JOINT_FRAME = 0.008  # s, the ERS-7 joint command period (125 Hz)
PG = 40  # joint frames per half step of the Elliptical walk (seed 4.3.1.6, Table 1)
STEPS_PER_CYCLE = 2 * PG  # "one step cycle has 2*PG steps = 80 steps" (seed 4.3.1.8)
STEP_PERIOD: float = STEPS_PER_CYCLE * JOINT_FRAME  # 0.64 s per walk cycle

# ----- the walk -------------------------------------------------------------------------
TRACTION_FORCE = 6.0  # N: most the paws can push with; leg load 1.0 at this force
TURN_TORQUE = 1.2  # N m
ACCEL_FORWARD = 1.0  # m/s^2, walk command ramp
ACCEL_LEFT = 1.0
ACCEL_TURN = 6.0  # rad/s^2
SLIP_SD = 0.05  # relative walk-speed noise per frame
TURN_DRIFT_SD = 0.03  # rad/s of heading drift noise per frame
ODOMETRY_SD = 0.04  # relative odometry noise

# ----- mouth, chin and holding the ball (seed 4.3.1.2) ----------------------------------------
MOUTH_BLOCKED = 0.30  # rad: a held ball stops the jaw here, short of a wider command
GRAB_REACH = 0.09  # m: grab zone, ball centre up to this far ahead of the chest
GRAB_HALF_WIDTH = 0.06  # m: grab zone half width
HOLD_SLOT = 0.03  # m: the held ball sits at most this far off the centre line
CHIN_HALF_WIDTH = 0.0087  # m: the ~3 cm^2 chin patch (seed 4.3.1.2), half of 1.73 cm
HOLD_FORCE = 4.0  # N: a pull stronger than this knocks a held ball loose
HOLD_LOSE_DISTANCE = 0.05  # m from its slot: the ball has been knocked loose

# ----- special actions (seed 4.3.1.6-4.3.1.8) ---------------------------------------------------
KICKS = {
    # name: (frames it lasts, frame it fires at, ball speed m/s, direction rad from the nose)
    "forward_kick": (18, 7, 2.2, 0.0),
    "upenn_left": (20, 8, 2.8, math.pi / 2),
    "upenn_right": (20, 8, 2.8, -math.pi / 2),
    "tap": (12, 4, 1.3, 0.0),  # a soft push with both front paws, for short passes
    "release": (4, 1, 0.0, 0.0),
}
KICK_REACH = (0.12, 0.33)  # m ahead of the body centre where a paw meets the ball
KICK_HALF_WIDTH = 0.12  # m
# The field's kick model is truest at the seed's good walk steps (4.3.1.8), the same table
# TurnKick fires by: one table, defined with the skill.
GOOD_STEPS = _SEED_GOOD_STEPS
KICK_STEP_WIDTH = 8.0  # steps: strength falls off as exp(-(off/width)^2) from a good step
KICK_MIN_STRENGTH = 0.35
KICK_DIRECTION_SD = 0.05  # rad at a good step; grows with (1 - strength)

# ----- the ball -------------------------------------------------------------------------------
ROLL_DECEL = 0.4  # m/s^2 rolling resistance on carpet
BALL_DAMPING = 0.85  # fraction of velocity kept per second (air and carpet drag)
BALL_ELASTICITY = 0.7
WALL_ELASTICITY = 0.6
