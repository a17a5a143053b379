"""The goal envs' per-tick shortcuts give what the plain computation gives, bit for bit: a twisting
plan's roles (RoleAssignment: a few array operations, the plan's own rule wherever a module is within
rounding of a decision, no computation while the centre moved less than its free move), a segment's
module roles (made anew only when the activation or the plan's roles were), and whole episodes of
OriPixelGoal-v0 with every shortcut against the plain rule at every tick."""

import math

import gymnasium as gym
import numpy as np
import pytest

import oripixel_gym  # noqa: F401  (registers the envs)
from oripixel_gym.core.config import SurfaceConfig
from oripixel_gym.core.constants import SERVO_CTRL_RANGE
from oripixel_gym.core.controller import REST, CPGController, SurfaceLayout, module_targets
from oripixel_gym.core.goal import commands
from oripixel_gym.core.goal.commands import CPGCommand, RoleAssignment, Segment
from oripixel_gym.core.objects import resolve_object
from oripixel_gym.core.published import PUBLISHED_PARAMS
from oripixel_gym.core.tasks import RotationPlan, Task, TranslationPlan, TwistPlan
from oripixel_gym.sim.reduced import FITTED_RESPONSE, ResponseSteps

LAYOUTS = {"5x5": SurfaceLayout.from_config(SurfaceConfig()),
           "3x3": SurfaceLayout.from_config(SurfaceConfig(rows=3, cols=3))}


def plan_rule(plan, layout, centre):
    return plan.assign_roles(layout.grid_index, layout.module_xy, centre)


def assert_same_roles(roles, plan, layout, centre):
    expected = plan_rule(plan, layout, centre)
    np.testing.assert_array_equal(roles, expected)
    assert roles.dtype == expected.dtype


@pytest.fixture
def rule_calls(monkeypatch):
    """How often TwistPlan's own assign_roles ran."""
    calls = []
    rule = TwistPlan.assign_roles

    def counted(self, *args):
        calls.append(1)
        return rule(self, *args)

    monkeypatch.setattr(TwistPlan, "assign_roles", counted)
    return calls


@pytest.mark.parametrize("layout", LAYOUTS, ids=str)
@pytest.mark.parametrize("rotation", [-1.0, -0.55, -0.02, 0.3, 0.81, 1.0])
def test_twisting_roles_are_the_plans_rule_along_random_walks(layout, rotation, rule_calls):
    """Plans made at random centres, then walks of the centre (steps of 0 to 2 mm): the roles at every
    centre are the plan's rule's, most centres need no computation, and the rule itself is rarely asked."""
    layout = LAYOUTS[layout]
    rng = np.random.default_rng(3)
    lo, hi = layout.module_xy.min(axis=0) - 0.03, layout.module_xy.max(axis=0) + 0.03
    calls, computed = 0, 0
    for _ in range(12):
        centre = rng.uniform(lo, hi)
        plan = TwistPlan(rng.uniform(-math.pi, math.pi), rotation, int(rng.choice([-1, 1])), layout.grid_index,
                         layout.module_xy, centre)
        roles = RoleAssignment(plan, layout)
        for _ in range(80):
            centre = centre + rng.normal(size=2) * rng.choice([0.0, 1e-5, 2e-4, 2e-3])
            before = roles._xy
            assert_same_roles(roles(centre), plan, layout, centre)
            calls += 1
            computed += roles._xy is not before
    assert computed < 0.6 * calls
    assert len(rule_calls) - calls <= 0.05 * calls  # less assert_same_roles' own calls


def test_roles_where_a_module_is_at_a_decision_are_the_plans_rule(rule_calls):
    """Centres that put a module at the dead band's edge (walking across it in 1e-10 m steps), a push of
    min_drive's length (rotation 0.8 inside the dead band) and a module's push half-way between two roles of
    its group: the plan's own rule decides there, and the roles are its roles everywhere."""
    layout = LAYOUTS["5x5"]
    module = layout.module_xy[12]
    plan = TwistPlan(0.4, 0.5, 1, layout.grid_index, layout.module_xy, module + [0.004, 0.001])
    roles = RoleAssignment(plan, layout)
    edge = module + plan.dead_band * np.array([math.cos(1.0), math.sin(1.0)])
    for k in range(-20, 21):
        centre = edge + k * 1e-10 * np.array([math.cos(1.0), math.sin(1.0)])
        assert_same_roles(roles(centre), plan, layout, centre)
    assert len(rule_calls) > 41  # besides assert_same_roles' 41, the rule decided at the edge
    rule_calls.clear()

    plan = TwistPlan(1.1, 0.8, -1, layout.grid_index, layout.module_xy, module + [0.002, 0.0])
    centre = module + [0.001, 0.003]
    assert_same_roles(RoleAssignment(plan, layout)(centre), plan, layout, centre)
    assert len(rule_calls) == 2
    rule_calls.clear()

    centre = module + [0.031, -0.017]
    plan = TwistPlan(-2.0, 0.6, 1, layout.grid_index, layout.module_xy, centre)
    angles, drive = plan.module_directions(layout.module_xy, centre)
    k = int(np.flatnonzero(drive & (np.hypot(*(layout.module_xy - centre).T) > plan.dead_band))[0])
    own = [i for i, r in enumerate(plan.roles) if r.group == layout.grid_index[k].sum() % 2]
    nearest = sorted(own, key=lambda i: abs(math.remainder(angles[k] - plan.role_angles[i], 2.0 * math.pi)))
    role_angles = plan.role_angles.copy()
    role_angles[nearest[0]], role_angles[nearest[1]] = angles[k] - 1e-4, angles[k] + 1e-4
    plan.role_angles = role_angles
    assert_same_roles(RoleAssignment(plan, layout)(centre), plan, layout, centre)
    assert len(rule_calls) == 2


@pytest.mark.parametrize("rotation", [-1.0, -0.4, 0.07, 0.9])
def test_the_free_move_is_a_bound(rotation):
    """At random centres: a centre moved by just under the free move, in any of 24 directions, gives the
    plan's rule the roles at the centre itself, and the free move is not always zero."""
    layout = LAYOUTS["5x5"]
    rng = np.random.default_rng(5)
    lo, hi = layout.module_xy.min(axis=0), layout.module_xy.max(axis=0)
    positive = 0
    for _ in range(60):
        made = rng.uniform(lo, hi)
        plan = TwistPlan(rng.uniform(-math.pi, math.pi), rotation, 1, layout.grid_index, layout.module_xy, made)
        roles = RoleAssignment(plan, layout)
        centre = made + rng.normal(size=2) * 0.004
        expected = roles(centre).copy()
        free = roles._free
        positive += free > 0.0
        for turn in np.linspace(0.0, 2.0 * math.pi, 24, endpoint=False):
            moved = centre + 0.999999 * free * np.array([math.cos(turn), math.sin(turn)])
            np.testing.assert_array_equal(plan_rule(plan, layout, moved), expected)
    assert positive > 30


def test_plans_that_do_not_twist():
    """A translation plan and a twist without rotation are asked once (their roles ignore the centre), a
    rotation plan at every call; all are the plan's rule."""
    layout = LAYOUTS["5x5"]
    rng = np.random.default_rng(7)
    for plan in (TranslationPlan("x", -1), TwistPlan(0.3, 0.0, 1, layout.grid_index, layout.module_xy,
                                                     layout.module_xy[7]), RotationPlan(+1)):
        roles = RoleAssignment(plan, layout)
        for _ in range(30):
            centre = rng.uniform(0.0, 0.5, 2)
            assert_same_roles(roles(centre), plan, layout, centre)


def test_a_segments_module_roles_are_the_controllers_along_a_walk():
    """A segment's module roles (activation and plan roles cached between ticks) are the controller's
    module_roles at every pose of a walk that changes both, and its module targets module_targets' of them."""
    layout = LAYOUTS["5x5"]
    params = PUBLISHED_PARAMS["fast", "Y+"]
    rng = np.random.default_rng(11)
    centre, yaw = np.array([0.21, 0.19]), 0.1
    plan = TwistPlan(0.9, 0.45, 1, layout.grid_index, layout.module_xy, centre)
    obj = resolve_object("ii")
    segment = Segment(CPGCommand(params, plan), CPGController(params, Task("t", plan, None, 0), layout, obj), 0,
                      0.0, 0.005)
    reference = CPGController(params, Task("t", plan, None, 0), layout, obj)
    targets = segment.role_targets(0, 2)
    changes = 0
    last = None
    for _ in range(300):
        centre = centre + rng.normal(size=2) * 1e-3
        yaw += rng.normal() * 0.01
        controls, roles = segment.module_targets(targets, centre, yaw)
        expected = reference.module_roles(centre, yaw)
        np.testing.assert_array_equal(roles, expected)
        np.testing.assert_array_equal(controls, module_targets(targets, expected))
        changes += last is not None and not np.array_equal(last, roles)
        last = roles.copy()
    assert changes > 5 and (last != REST).any()


def test_the_response_clips_targets_as_np_clip():
    """Targets outside the servos' range and NaN go through the response as np.clip's values."""
    steps = ResponseSteps(FITTED_RESPONSE, 5e-3, 0.03)
    rng = np.random.default_rng(2)
    targets = rng.uniform(-0.5, 2.5, (4, 25, 3))
    targets[1, 3, 2] = np.nan
    angles = rng.uniform(0.2, 1.2, (25, 3))
    a, lead = steps.run(angles, targets)
    b, lead_clipped = steps.run(angles, np.clip(targets, *SERVO_CTRL_RANGE))
    np.testing.assert_array_equal(a, b)
    np.testing.assert_array_equal(lead, lead_clipped)


def plain_roles(self, centre_xy):
    return self.plan.assign_roles(self.layout.grid_index, self.layout.module_xy, centre_xy)


def episode(kwargs, seed, n):
    env = gym.make("OriPixelGoal-v0", record_trajectory=True, **kwargs)
    obs, _ = env.reset(seed=seed)
    rng = np.random.default_rng(seed)
    out = [obs]
    for _ in range(n):
        obs, reward, terminated, truncated, info = env.step(rng.uniform(-1, 1, env.action_space.shape).astype(np.float32))
        out.append((obs, reward, info["trajectory"]["controls"], info["trajectory"]["active"], info["fallback"]))
        if terminated or truncated:
            break
    env.close()
    return out


@pytest.mark.parametrize("kwargs", [dict(physics="fast", decision_period=0.25, max_time=10.0),
                                    dict(physics="reduced", decision_period=0.25, rows=3, cols=3, obj="ii",
                                         transition=0.2, max_time=10.0)], ids=["fast", "reduced-3x3"])
def test_an_episode_with_the_plain_rule_at_every_tick_is_the_same(kwargs, monkeypatch):
    """Seeded random actions (twists of every rotation): observations, rewards, every physics step's servo
    targets and every tick's activation equal an episode with the plan's own rule at every tick."""
    lean = episode(kwargs, 4, 12)
    monkeypatch.setattr(commands.RoleAssignment, "__call__", plain_roles)
    plain = episode(kwargs, 4, 12)
    assert len(lean) == len(plain) > 5
    np.testing.assert_array_equal(lean[0], plain[0])
    for a, b in zip(lean[1:], plain[1:]):
        for x, y in zip(a, b):
            np.testing.assert_array_equal(x, y)
