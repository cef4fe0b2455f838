"""CMAoE's objective table (the paper's Table III): how S' differs from S in time only.

- The headline is the makespan difference lambda' - lambda (positive: the user's
  solution is longer).
- One column per robot that has a changed task, in the domain's robot order.
- A robot's tasks are the tasks it works **in S'** (the user's solution the table
  describes). A task a robot gains is listed under it when its task time beta differs
  from the task's time in S; a task it loses is not listed under it (it is listed under
  the robots that work it in S', if its time changed). Every task is worked in both
  solutions, so each task's difference beta'_m - beta_m is defined.
- Decrease lists the tasks whose time fell, with the total fall; Increase the tasks whose
  time rose, with the total rise. Each task's whole difference counts once per robot of
  its S' coalition, so the columns do not add up to the makespan difference.
"""

from __future__ import annotations

from dataclasses import dataclass
from typing import Any

from cemrs_core.plugin import Claim, Domain, Factor, Solution, relative_change

EPS = 1e-6  # seconds: task times closer than this are equal


@dataclass(frozen=True)
class Cell:
    """Tasks (domain order) and the total of their time differences, in seconds (>= 0)."""

    tasks: tuple[str, ...]
    seconds: float

    def to_json(self) -> dict[str, Any]:
        return {"tasks": list(self.tasks), "seconds": self.seconds}


@dataclass(frozen=True)
class Column:
    robot: str
    decrease: Cell
    increase: Cell

    def to_json(self) -> dict[str, Any]:
        return {"robot": self.robot, "decrease": self.decrease.to_json(),
                "increase": self.increase.to_json()}


@dataclass(frozen=True)
class ObjectiveTable:
    system_makespan: float
    foil_makespan: float
    columns: tuple[Column, ...]
    task_differences: tuple[tuple[str, float], ...]  # (task, beta' - beta) for changed tasks

    @property
    def difference(self) -> float:
        """lambda' - lambda in seconds: > 0 when the user's solution is longer."""
        return self.foil_makespan - self.system_makespan

    def to_json(self) -> dict[str, Any]:
        return {
            "makespan": {"system": self.system_makespan, "foil": self.foil_makespan,
                         "difference": self.difference},
            "robots": [c.to_json() for c in self.columns],
            "task_differences": {t: d for t, d in self.task_differences},
        }


def objective_table(domain: Domain, system: Solution, foil_solution: Solution) -> ObjectiveTable:
    """The table for two feasible solutions of the same domain."""
    if system.makespan is None or foil_solution.makespan is None:
        raise ValueError("the objective table compares two feasible solutions")
    diff = {t.name: foil_solution.task_time(t.name) - system.task_time(t.name) for t in domain.tasks}
    columns = []
    for robot in domain.robots:
        mine = [t.name for t in domain.tasks if robot.name in foil_solution.allocation.get(t.name, [])]
        down = tuple(t for t in mine if diff[t] < -EPS)
        up = tuple(t for t in mine if diff[t] > EPS)
        if down or up:
            columns.append(Column(
                robot=robot.name,
                decrease=Cell(down, sum((-diff[t] for t in down), 0.0)),
                increase=Cell(up, sum((diff[t] for t in up), 0.0)),
            ))
    changed = tuple((t, d) for t, d in diff.items() if abs(d) > EPS)
    return ObjectiveTable(system.makespan, foil_solution.makespan, tuple(columns), changed)


def objective_factors(domain: Domain, system: Solution, foil_solution: Solution) -> list[Factor]:
    """The objective differences CMAoE shows: the makespan and every changed task time."""
    assert system.makespan is not None and foil_solution.makespan is not None
    out = [Factor(kind="makespan", subject=None, system=system.makespan, foil=foil_solution.makespan,
                  change=relative_change(system.makespan, foil_solution.makespan), critical=True)]
    for t in domain.tasks:
        before, after = system.task_time(t.name), foil_solution.task_time(t.name)
        if abs(after - before) > EPS:
            out.append(Factor(kind="task_time", subject=t.name, system=before, foil=after,
                              change=relative_change(before, after), critical=True))
    return out


def table_claims(table: ObjectiveTable | None) -> list[Claim]:
    """The numbers the table states, for ``--verify``: both makespans, their difference,
    and each cell's total as the sum of its tasks' differences (negative for Decrease)."""
    if table is None:
        return []
    out = [Claim(quantity="makespan", of="system", value=table.system_makespan),
           Claim(quantity="makespan", of="foil", value=table.foil_makespan),
           Claim(quantity="makespan_difference", of="foil", value=table.difference)]
    for col in table.columns:
        for cell, sign in ((col.decrease, -1.0), (col.increase, 1.0)):
            claim = Claim(quantity="task_time_difference", subject="+".join(cell.tasks), of="foil",
                          value=sign * cell.seconds)
            if cell.tasks and claim not in out:
                out.append(claim)
    return out
