"""Plans that stand: the chosen dance is played in MuJoCo before anyone dances it.

Every clip passes the physics check alone (motion_library.feasibility), but a dance joins clips,
warps them by up to 10 % and re-times them onto the beats; a join can still tip the robot. So the
plan is simulated whole (headless, as fast as the CPU allows); if the robot falls, the clip of
the segment it fell in (and, when the fall comes within a beat of that segment's start, the
clip before it: the join) is excluded there, and the song is planned again, up to MAX_ROUNDS
times. A plan that still falls then is refused (PlanningError), so that nothing dances it on a
robot; the experiment, which measures falls, asks for it anyway.
"""

from __future__ import annotations

from dataclasses import dataclass, field

import numpy as np

from dance_planner.errors import PlanningError
from dance_planner.planner import ClipSource, Plan, plan_dance, plan_trajectory
from music_analyzer.analysis import MusicAnalysis

MAX_ROUNDS = 6


@dataclass
class StandingPlan:
    plan: Plan
    rounds: int  # plans simulated
    excluded: dict[int, set[str]] = field(default_factory=dict)  # segment: the clips a fall excluded there
    fell: bool = False  # the last plan still falls (after MAX_ROUNDS)
    fallen: list[tuple[str, float]] = field(default_factory=list)  # (clip, music time) of each fall, in order

    def summary(self) -> str:
        """One line on what the check did ("" when the first plan stood)."""
        if not self.fallen:
            return ""
        falls = ", ".join(f"{clip} at {t:.1f} s" for clip, t in self.fallen)
        return (f"physics check: the robot fell in {falls}; " +
                ("the last plan still falls" if self.fell else f"plan {self.rounds} stands without them"))


def fall_time(plan: Plan, library: ClipSource) -> float | None:
    """Music time (s) at which the robot falls dancing ``plan`` in MuJoCo, or None."""
    from servo_driver.controller import execute, slow_move
    from servo_driver.executor import TrajectoryExecutor
    from servo_driver.mujoco_backend import MujocoBackend

    robot = library.robot
    backend = MujocoBackend(robot=robot)
    backend.connect()
    try:
        executor = TrajectoryExecutor(robot.joints, plan.rate_hz, initial=backend.read_states().position)
        backend.set_torque(True)
        first = plan.synthesis.positions[0]
        execute(backend, executor, slow_move(robot.joints.names, executor.command, first), settle=0.2)
        trajectory = plan_trajectory(plan, start_time=backend.now() + 0.05)
        execute(backend, executor, trajectory, settle=0.3)
        balance = backend.balance()
        if balance is None or not balance.fell or balance.fall_time is None:
            return None
        return float(balance.fall_time - trajectory.start_time - plan.synthesis.preroll)
    finally:
        backend.close()


def plan_standing(analysis: MusicAnalysis, library: ClipSource, weights: dict[str, float] | None = None,
                  solver: str = "auto", baseline: str | None = None, seed: int = 0,
                  rounds: int = MAX_ROUNDS, accept_falling: bool = False) -> StandingPlan:
    """``plan_dance``, then simulated: a plan whose dance falls is planned again without the clip
    it fell in (see the module's text). Raises PlanningError as plan_dance does, also when the
    exclusions leave a segment no clip, and when the plan of the last round still falls (unless
    ``accept_falling``: then it is returned with ``fell`` set)."""
    excluded: dict[int, set[str]] = {}
    fallen: list[tuple[str, float]] = []
    plan = plan_dance(analysis, library, weights, solver, baseline, seed=seed)
    for round_ in range(1, rounds + 1):
        fell_at = fall_time(plan, library)
        if fell_at is None:
            return StandingPlan(plan, round_, excluded, fallen=fallen)
        starts = np.array([s.start for s in plan.segments])
        i = max(int(np.searchsorted(starts, fell_at, side="right")) - 1, 0)
        fallen.append((plan.segments[i].clip, fell_at))
        for k in range(len(plan.segments)):  # a clip the robot fell in is danced nowhere
            excluded.setdefault(k, set()).add(plan.segments[i].clip)
        beat = 60.0 / max(analysis.tempo_bpm, 1.0)
        if i > 0 and fell_at - plan.segments[i].start < beat:
            excluded[i - 1].add(plan.segments[i - 1].clip)
        if round_ < rounds:
            plan = plan_dance(analysis, library, weights, solver, baseline, seed=seed, exclude=excluded)
    standing = StandingPlan(plan, rounds, excluded, fell=True, fallen=fallen)
    if not accept_falling:
        raise PlanningError(f"no plan stands: the physics check tried {rounds} ({standing.summary()}); "
                            "dance fewer or calmer clips, or turn the check off (dance --no-physics-check, the "
                            "planner's physics_check:=false) to watch the fall in the simulator")
    return standing
