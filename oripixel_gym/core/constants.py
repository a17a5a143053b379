"""Physical constants of Ori-Pixel, in SI units (m, kg, s, rad) unless a name says otherwise.

Every number here comes from the paper (`cpg-oripixel-surface.tex`) or from the reference model
of the authors' simulation; the module that uses a constant names it, nothing is repeated.
"""

from __future__ import annotations

import math

# --- Grid --------------------------------------------------------------------------------------
GRID_ROWS = 5  # modules along y
GRID_COLS = 5  # modules along x
GRID_PITCH = 0.120  # module centre spacing, m (same in x and y)

# --- One Canfield module -----------------------------------------------------------------------
BASE_SIZE = (0.060, 0.060, 0.003)  # full size of the base plate, m
BASE_MASS = 0.100
SEAT_SIZE = (0.010, 0.010, 0.040)  # leg seat box, m; its top carries the B joint
JOINT_RADIUS = 0.02021  # r: distance of B and R joints from the base / top centre, m
LINK_LENGTH = 0.030  # l: lower and upper link length, m
LINK_RADIUS = 0.0015
LINK_MASS = 0.005
SHORT_LINK_LENGTH = JOINT_RADIUS  # link from the R joint to the top-plate centre, m
TOP_PLATE_SIZE = (0.100, 0.100, 0.004)  # full size, m
TOP_PLATE_MASS = 0.100
TOP_PLATE_AREA = TOP_PLATE_SIZE[0] * TOP_PLATE_SIZE[1]

# The paper's Eq. 1 places legs at azimuths 0, 2pi/3, 4pi/3 in the module's kinematic frame.
# The leg seats sit at world azimuths 30, 150 and 270 deg, so the kinematic frame is the world
# frame turned by +30 deg about z.
IK_LEG_AZIMUTHS = (0.0, 2.0 * math.pi / 3.0, 4.0 * math.pi / 3.0)
IK_FRAME_YAW = math.radians(30.0)

# --- Joints and servos -------------------------------------------------------------------------
LEG_ANGLE_MIN = math.radians(1.0)  # B and R joint range and IK workspace limit
LEG_ANGLE_MAX = math.radians(89.0)
ELBOW_ANGLE_RANGE = (math.radians(1.0), math.radians(179.0))  # M joint, fold about x
BALL_SIDE_RANGE = (math.radians(-45.0), math.radians(45.0))  # M joint, about y
JOINT_STIFFNESS = 0.2  # N m / rad, every linkage hinge (paper, Sec. II-B)
JOINT_DAMPING = 0.1  # N m s / rad
SERVO_CTRL_RANGE = (0.1, 1.57)  # rad, position servo on each B joint
SERVO_KP_PAPER = 5.0  # N m / rad, the value the paper states
SERVO_KP = 1.0  # N m / rad, the authors' optimisation script; reproduces the prototype speeds
SETTLE_LEG_ANGLE = math.radians(45.0)  # every servo during the settle phase
# Inactive modules retract fully. The authors command 85 deg on a servo measured from the
# vertical, which is 5 deg above the horizontal in our B-joint angle (Eq. 1's theta).
RETRACTED_LEG_ANGLE = SERVO_CTRL_RANGE[0]  # 5 deg, bounded by the servo range (5.7 deg)

# Servo calibration of the prototype: the IK angle over [0, 90] deg is sent to the XL-320 as
# [6, 60] deg (kinematic model to servo zero).
SERVO_CALIBRATION_IK_DEG = (0.0, 90.0)
SERVO_CALIBRATION_SERVO_DEG = (6.0, 60.0)

# --- Simulation (paper Sec. II-B) ----------------------------------------------------------------
TIMESTEP = 5e-4
SOLVER_TOLERANCE = 1e-6
LS_ITERATIONS = 30
GRAVITY = -9.81
FRICTION = 0.5  # sliding friction plate/object, the paper's calibrated value
TORSIONAL_FRICTION = 0.01
ROLLING_FRICTION = 0.01
WELD_SOLREF = (1e-8, 3.0)
WELD_SOLIMP = (1.0, 1.0, 0.0001, 0.95, 6.0)
CONTACT_SOLREF = (0.01, 1.0)
CONTACT_SOLIMP = (0.95, 0.99, 0.0001, 0.5, 2.0)  # MuJoCo defaults for midpoint, power

# --- Episode protocol ----------------------------------------------------------------------------
TRIAL_DURATION = 5.0  # s of CPG per episode
SETTLE_DURATION = 1.0  # s with every servo at SETTLE_LEG_ANGLE before the trial
DROP_HEIGHT = 0.020  # object released this far above the top plates, m
CONTROL_RATE = 100.0  # Hz, module activation updates in simulation
HARDWARE_CONTROL_RATE = 20.0  # Hz, the prototype's servo command rate

# --- Cost weights (alpha, beta, gamma, varsigma) of Eq. 4 ----------------------------------------
MODE_WEIGHTS = {
    "fast": (-1.0, 0.0, 0.0, 0.0),
    "smooth": (-0.2, 0.3, 0.3, 0.3),
    "rotation": (1.0, -1.0, 0.0, 0.0),
}

# --- Units of Eq. 4's terms ----------------------------------------------------------------------
# The paper does not state the units of J's terms. Per choice of ``cost_units``: the factors that
# turn metres and radians into the cost's units, (length, angle), applied to v [m/s] and max z [m],
# and to omega [rad/s], roll and pitch [rad]. "si": m/s, m, rad/s, rad; "mm": mm/s, mm, rad/s, rad;
# "mm-deg": mm/s, mm, deg/s, deg.
COST_UNIT_SCALES = {"si": (1.0, 1.0), "mm": (1000.0, 1.0), "mm-deg": (1000.0, 180.0 / math.pi)}
COST_UNITS = tuple(COST_UNIT_SCALES)
# Default units per mode (explicit weights: si), measured on fast physics (tests/test_cost_units.py,
# docs/reproduction.md#cost-units). Smooth mode in si optimises to standing still: tilt [rad] makes most of J's
# spread and 0.01 rad weighs as much as 15 mm/s. In mm a moving set wins but tilt and yaw no
# longer count (their spread is at most 1/150 of the others'); in mm-deg a moving set wins and v,
# max z and tilt all count, as the paper's "minimizing rotation, tilting, and shaking" asks. Fast mode's J is -v,
# the same optimum in any units: it stays in m/s. Rotation stays in si (its optimum unchanged; in
# mm, 1 mm/s of drift weighs as much as 1 rad/s of turning and a set that does not turn wins).
MODE_COST_UNITS = {"fast": "si", "smooth": "mm-deg", "rotation": "si"}
# J of a parameter set whose CPG leaves the IK workspace, or whose simulation is unhealthy, in si
# (reward -1); scaled as v and max z are (1000 in mm and mm-deg: every feasible smooth J measured
# lies in -1.5 .. 7.1 there, so 1 would rank infeasible sets above most feasible ones).
INFEASIBLE_COST = 1.0
