"""The surface as mathematics, shared by simulation and hardware; nothing here imports MuJoCo.

Settings (:mod:`.config`) and physical constants (:mod:`.constants`), geometry and inverse kinematics,
the CPG, tasks and motion plans, module coverage and activation (:mod:`.controller`), objects
(:mod:`.objects`), trajectory metrics and the cost of Eq. 4 (:mod:`.metrics`), one trial as both envs see
it (:mod:`.trial`), the published parameter sets and the surface's symmetries between tasks
(:mod:`.symmetry`), the goal task of the closed-loop envs (:mod:`.goal`), and what every env shares at
its API (:mod:`.env_api`, with the array checks of :mod:`.checks` and the JSON types of :mod:`.jsonable`).
"""
