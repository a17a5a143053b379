"""The MjSpec-built linkage model and the MJCF assets shipped with the package."""

from importlib import resources

import mujoco
import numpy as np
import pytest

from oripixel_gym.core.config import SurfaceConfig
from oripixel_gym.core.geometry import top_plate_rest_z
from oripixel_gym.core.objects import OBJECTS
from oripixel_gym.sim.model import build_model

DOF_PER_MODULE = 3 * 5 + 6  # per leg B + ball (3) + R; free top plate


@pytest.mark.parametrize("rows, cols", [(5, 5), (2, 3)])
def test_every_module_is_a_full_closed_chain(rows, cols):
    model = build_model(SurfaceConfig(rows=rows, cols=cols), OBJECTS["ii"])
    n = rows * cols
    assert model.nv == n * DOF_PER_MODULE + 6
    assert model.nu == 3 * n and model.neq == 3 * n
    assert all(model.eq_type[i] == mujoco.mjtEq.mjEQ_WELD for i in range(model.neq))
    opt = model.opt
    assert opt.timestep == 5e-4 and opt.integrator == mujoco.mjtIntegrator.mjINT_EULER
    assert opt.solver == mujoco.mjtSolver.mjSOL_NEWTON and opt.tolerance == 1e-6 and opt.ls_iterations == 30
    colliding = {model.geom(i).name for i in range(model.ngeom) if model.geom_contype[i] or model.geom_conaffinity[i]}
    assert colliding == {"floor", "object"} | {f"m{ix}_{iy}_plate" for ix in range(cols) for iy in range(rows)}


def test_physics_arguments_reach_the_model():
    model = build_model(SurfaceConfig(rows=1, cols=1, servo_kp=5.0, joint_stiffness=0.3, joint_damping=0.2,
                                      friction=0.4, physics="fast", timestep=1e-3), OBJECTS["i"])
    assert model.actuator_gainprm[0, 0] == 5.0 and model.actuator_biasprm[0, 1] == -5.0
    hinge = model.jnt_type == mujoco.mjtJoint.mjJNT_HINGE
    assert hinge.sum() == 15 and np.all(model.jnt_stiffness[hinge] == 0.3) and np.all(model.dof_damping[model.jnt_dofadr[hinge]] == 0.2)
    assert model.geom("object").friction[0] == 0.4 and model.opt.timestep == 1e-3


def test_rest_pose_is_assembled_and_holds_still():
    model = build_model(SurfaceConfig(rows=1, cols=1), None)
    data = mujoco.MjData(model)
    data.ctrl[:] = np.radians(45)
    mujoco.mj_step(model, data, nstep=4000)
    plate = data.body("m0_0_plate")
    for k in range(3):  # welds hold: short links stay on the plate
        short = data.body(f"m0_0_short{k}")
        assert np.linalg.norm(short.xpos - plate.xpos) == pytest.approx(0.02021, abs=2e-4)
    assert plate.xpos[2] + 0.004 == pytest.approx(top_plate_rest_z(), abs=1e-3)
    assert np.abs(data.qvel).max() < 1e-3


def test_shipped_mjcf_assets_compile_to_the_built_model():
    built = build_model(SurfaceConfig(), OBJECTS["i"])
    xml = resources.files("envs_assets").joinpath("oripixel_5x5_object_i.xml").read_text()
    shipped = mujoco.MjModel.from_xml_string(xml)
    assert (shipped.nq, shipped.nv, shipped.nu, shipped.neq, shipped.nbody) == \
        (built.nq, built.nv, built.nu, built.neq, built.nbody)
    np.testing.assert_allclose(shipped.body_pos, built.body_pos, atol=1e-6)
    module = mujoco.MjModel.from_xml_string(resources.files("envs_assets").joinpath("canfield_module.xml").read_text())
    assert module.nv == DOF_PER_MODULE and module.nu == 3
