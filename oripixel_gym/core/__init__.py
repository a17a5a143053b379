"""The surface as mathematics, shared by simulation and hardware; nothing here imports MuJoCo.

Settings (:mod:`.config`), geometry and inverse kinematics, the CPG, tasks and motion plans, module
coverage and activation (:mod:`.controller`), objects, metrics and the cost of Eq. 4 (:mod:`.trial`),
the published parameter sets, and the goal task of the closed-loop envs.
"""
