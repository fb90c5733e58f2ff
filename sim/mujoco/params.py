"""Numbers of the MuJoCo world and its ERS-7-sized quadruped, in SI units.

Seed sections are cited where a number comes from ``seeds/001``; the rest are our
estimates for a Sony ERS-7 (about 0.30 m x 0.18 m overall, 1.6 kg) on carpet, chosen so
that the robot walks on a low, wide trot with stiff position servos.
"""

from __future__ import annotations

import math

from skills.contract import FRAME_RATE as FRAME_RATE  # Hz, s: the robot contract's, read here as P.*
from skills.contract import FRAME_TIME as FRAME_TIME

from .. import ers7 as _ERS7
from .. import field as _FIELD

# ----- timing ----------------------------------------------------------------------------
JOINT_FRAMES = 4  # joint-command periods per behaviour frame
JOINT_FRAME = FRAME_TIME / JOINT_FRAMES  # s: 8.3 ms, the ERS-7's 8 ms joint period made to fit a frame
PHYSICS_STEPS = 2  # MuJoCo steps per joint frame
TIMESTEP = JOINT_FRAME / PHYSICS_STEPS  # s: 240 Hz physics

# ----- the body -----------------------------------------------------------------------------
TORSO_HALF = (0.12, 0.05, 0.035)  # m: torso box half sizes (x forward, y left, z up)
TORSO_MASS = 1.0  # kg, battery included
BATTERY_MASS = 0.35  # kg: the battery in the belly; ahead of the centre the trot does not rock
BATTERY_X = 0.10  # m: on the diagonal support lines the body tips less (tuned, see tests)
HIP_X_FRONT = 0.09  # m: front hips ahead of the torso centre
HIP_X_REAR = 0.09  # m: rear hips behind it
HIP_Y = 0.05  # m: hips either side of the centre line
HIP_Z = -0.025  # m: hips below the torso centre
THIGH = 0.07  # m: upper leg (ERS-7 about 69.5 mm)
SHANK = 0.075  # m: lower leg to the paw centre (ERS-7 about 76 mm)
PAW_RADIUS = 0.012  # m
THIGH_MASS = 0.05  # kg
SHANK_MASS = 0.05  # kg, paw included
LEG_TORQUE = 1.5  # N m: leg servo torque limit (estimate for the ERS-7's geared servos)
LEG_KP = 25.0  # N m/rad: position servo stiffness
LEG_KV = 0.5  # N m s/rad: servo damping
LEG_ARMATURE = 0.002  # kg m^2: reflected rotor inertia of a geared servo
LEG_DAMPING = 0.02  # N m s/rad: joint friction loss as damping
ABDUCTOR_RANGE = (0.6, 1.5)  # rad inward, outward (the ERS-7's J2 swings a leg far out)
LEGS = ("fl", "fr", "rl", "rr")  # front-left, front-right, rear-left, rear-right
LEG_JOINTS = ("abductor", "rotator", "knee")  # each leg, in that order along the chain

# ----- head, mouth, chin, infrared ------------------------------------------------------------
# The head is laid out so that in the grab posture (tilt down to GrabBall's -1.2 rad, the
# head nodded up, mouth open; seed 4.3.1.2) the opened jaw slopes like a ramp: the ball the
# creeping robot walks onto slides in under it, then stops the jaw short of its command and
# presses the chin patch. Side cheeks on the jaw drag a held ball round when the robot turns.
NECK_POS = (0.143, 0.0, -0.05)  # m: the tilt joint, from the torso centre (low on the chest)
NECK_TOP = (0.0, 0.07)  # m: the pan and nod joints, up from the tilt joint (head level)
CAMERA_POS = (0.027, 0.05)  # m: camera from the pan joint: 0.17 m ahead, 0.20 m up standing
HEAD_CENTRE = (-0.005, 0.032)  # m: head box centre from the pan joint
HEAD_HALF = (0.035, 0.032, 0.029)  # m: head box half sizes
JAW_HINGE = (-0.02, -0.006)  # m: jaw hinge from the pan joint, under the head; the jaw points forward
GRAB_RAISE = 0.0  # m: the grab posture first stands the front this much higher ...
GRAB_RAISE_S = 0.3  # s ... for this long, while the creeping robot takes the ball in under its head,
GRAB_LOWER_S = 0.1  # s ... then lowers it over this long ...
GRAB_CROUCH = -0.025  # m ... to this (a crouch), pressing the jaw onto the ball while GrabBall
GRAB_CROUCH_UNTIL = 0.5  # s checks it (frame 18, seed 4.3.1.2); holding, the body stands up again
GRAB_NOD = 0.8  # rad: an open mouth nods the head up (the jaw over the ball, the ERS-7's +45 deg)
CHEST_HALF = (0.02, 0.03, 0.0225)  # m: chest plate below the torso's front, the held ball's backstop
HELD_BALL_X = 0.23  # m ahead of the torso centre: where the grab posture holds the ball
CHEST_FRONT = 0.155  # m: its front face ahead of the torso centre (field2d's chest, BODY_LENGTH / 2)
HEAD_MASS = 0.18  # kg, neck included
HEAD_TORQUE = 1.2  # N m: tilt, pan and nod servo limit (estimate)
HEAD_KP = 6.0  # N m/rad
HEAD_KV = 0.12
MOUTH_TORQUE = 0.25  # N m: the jaw servo is weak, a ball stops it (seed 4.3.1.2)
MOUTH_KP = 1.0
MOUTH_KV = 0.02
NOD_RANGE = (-0.3, 0.8)  # rad: ERS-7 nod about -15 to +45 deg
JAW_LENGTH = 0.11  # m
CHEEK_HALF = (0.015, 0.004, 0.015)  # m: the jaw's side cheeks, which cup a held ball ...
CHEEK_Y = 0.05  # m: ... at its sides, so it turns with the head (a ball pinned on top only rolls)
CHEEK_AT = 0.6  # share of the jaw's length where the cheeks sit
JAW_REST = 0.6  # rad: the jaw is bent up this much from the head's underside, so that opened in
# the grab posture it slopes like a ramp the incoming ball slides under (closed, it juts forward
# like a snout; the infrared sensor sits above it)
CHIN_PATCH = 0.0087  # m: half side of the ~3 cm^2 chin touch patch (seed 4.3.1.2)
IR_RANGE = _ERS7.IR_RANGE  # m: the ERS-7 head's far infrared sensor
IR_SD = _ERS7.IR_SD

# ----- the ball and the field ------------------------------------------------------------------
BALL_RADIUS = _FIELD.BALL_RADIUS  # m
BALL_MASS = _FIELD.BALL_MASS  # kg
BALL_ROLLING = 0.0025  # m: rolling friction, about 0.4 m/s^2 of deceleration on carpet
BALL_SLIDING = 0.5
CARPET_FRICTION = 1.0  # paws on carpet
WALL_HEIGHT = 0.10  # m
WALL_THICKNESS = 0.02  # m

# ----- fall detection -------------------------------------------------------------------------
FALLEN_UP_Z = math.cos(math.radians(50))  # body z-axis this far from vertical: fallen
FALLEN_FRAMES = 10  # frames tipped over before the robot counts as fallen
UPRIGHT_UP_Z = math.cos(math.radians(20))  # fallen until the get-up ends with the body this near upright
GET_UP_JOINT_SPEED = 8.0  # rad/s: get-up key poses move no leg joint faster (the walk's own peaks are ~9)
