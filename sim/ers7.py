"""The simulated Sony ERS-7: the numbers every simulator of it shares, in SI units.

Body size and mass, the head camera and its noise model (read by ``sim.camera``), the
infrared rangefinder, head and mouth speeds, the grab and hold head tilts and the
localisation error (``sim.world.localisation``). A simulator's own physics numbers stay
in its ``params`` (field2d's traction and slip, MuJoCo's servos and legs). Where a number
comes from the seed (``seeds/001``) the section is cited; the rest are our estimates for
an ERS-7 on the 2004 legged-league carpet.
"""

from __future__ import annotations

from skills.contract import ERS7, FRAME_RATE

# ----- the body: the robot profile's (skills.contract.ERS7) ------------------------------------
BODY_LENGTH = ERS7.body_length  # m
BODY_WIDTH = ERS7.body_width  # m
BODY_MASS = ERS7.mass  # kg

# ----- localisation ----------------------------------------------------------------------------
POSE_SD_XY = 0.08  # m, stationary localisation error
POSE_SD_THETA = 0.05  # rad
POSE_ERROR_KEEP = 0.97  # per frame: the localisation error drifts slowly (AR(1))

# ----- head, camera, infrared ------------------------------------------------------------------
HEAD_SPEED = 4.0  # rad/s, pan and tilt
CAMERA_FORWARD = ERS7.camera_forward  # m, camera ahead of the body centre
CAMERA_HEIGHT = ERS7.camera_height  # m above the carpet
HFOV: float = ERS7.hfov  # rad, the camera's field of view
VFOV: float = ERS7.vfov
BALL_RANGE = 4.5  # m, farthest ball a blob can be found
ROBOT_RANGE = 3.5  # m
MISS_BASE = 0.03  # probability of missing a visible ball, plus MISS_PER_METRE per metre
MISS_PER_METRE = 0.04
BLUR_ONSET = 1.5  # rad/s of camera rotation where motion blur starts
BLUR_MISS = 0.35  # extra miss probability per rad/s beyond the onset (capped at 0.8)
DIST_SD: tuple[float, float, float] = (0.02, 0.03, 0.02)  # distance sd = a + b d + c d^2 (m)
HEADING_SD: tuple[float, float] = (0.015, 0.01)  # heading sd = a + b d (rad)
CHIN_BLIND_TILT = -1.0  # rad: with the head pushed down this far ...
CHIN_BLIND_RANGE = 0.15  # m: ... a ball this close to the camera is hidden by chin and mouth
GOAL_SIGHT = 0.6  # m: goal walls nearer than this fill the image with goal colour
GOAL_RAYS = 7  # rays across the image for the goal-colour share
IR_RANGE = 0.90  # m, the ERS-7 head's far infrared sensor
IR_SD = 0.01  # m

# ----- mouth and holding the ball (seed 4.3.1.2) --------------------------------------------------
MOUTH_SPEED: float = 0.96 / 13 * FRAME_RATE  # rad/s: fully open in the 13 frames between frame 5 and 18
GRAB_TILT = -0.9  # rad: head at least this far down to take the ball under the chin
HOLD_TILT = -0.7  # rad: the ball stays held while the head is below this
GRAB_MOUTH_MIN = 0.25  # rad: the mouth must be this open to scoop the ball in
