"""The goal task of ``OriPixelGoal-v0`` and ``OriPixelRealGoal-v0``, MuJoCo-free and shared by simulation and hardware.

* :mod:`.task`: what an action and the object's motion mean (:class:`~.task.GoalTask`: spaces, goal
  draw, observation, plan and CPG parameters of an action, success and reward terms);
* :mod:`.commands`: how the CPG commands run (:class:`~.commands.CommandSchedule`: phase-continuous
  segments, the transition blend, the fit into the IK workspace);
* :mod:`.step`: one decision step, written once (:class:`~.step.GoalEpisode`); each env supplies how
  a period runs and how the object is seen (:class:`~.step.PeriodRunner`);
* :mod:`.pair`: the step of two objects, each with its own goal and command (:class:`~.pair.PairEpisode`: two
  :class:`~.step.GoalEpisode` on one period, ``OriPixelTwoObjects-v0``);
* :mod:`.rollout`: one episode of a policy on either env (:func:`~.rollout.run_goal_episode`).
"""
