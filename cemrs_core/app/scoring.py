"""The study's metrics for one run (one operator, one scenario, one explainer).

Shared by the study harness (simulated operators) and the console's study mode (people),
so both write the same numbers:

- RTE%, TRE%, RSE%: of the injected robot-trait, task-requirement and speed errors, the
  share still wrong at the end (empty when none of that kind was injected);
- remaining: every entry of D that differs from D* at the end (injected or introduced);
- repairs: every change made to D; extraneous: the repairs that did not set an entry to
  its true value (a right value made wrong, or a wrong one changed to another wrong one);
- UE: repairs per error fixed (1.0 is the paper's dashed line: no redundant repair; empty
  when nothing was fixed);
- IDP, IDA: 1 when the operator's "D looks right" before any explanation (IDP) and at the
  end (IDA) matches whether D really equals D* then, else 0;
- changing, changing_wrong: of the injected errors, those that change S on their own
  (``changes_plan``: D* with that one value wrong plans differently from D*), and how many
  of those are still wrong at the end. An error that changes no plan is one no operator who
  judges plans can see; the errors that do are what an explanation can be asked about;
- costly, costly_wrong: of those, the ones whose plan, re-timed under D*, is infeasible or
  of another makespan than S* (the rest only tip the planner between equally good plans);
- fixed_after: the injected errors set right after 0, 1, ..., foils questions (each count
  taken after the repairs that followed that question), ';'-separated; empty when the run
  did not record it (a failed run, the console's study mode, a CSV of an earlier version).
"""

from __future__ import annotations

from collections.abc import Sequence
from dataclasses import asdict, dataclass, fields

from cemrs_core.model.domain import Domain
from cemrs_core.model.entries import Entry, differences, value_of

GROUPS = ("robot", "task", "speed")


@dataclass(frozen=True)
class RepairMade:
    """A repair as it happened: the entry, its value before and after."""

    entry: Entry
    before: float
    after: float


@dataclass(frozen=True)
class Score:
    injected: dict[str, int]
    still_wrong: dict[str, int]
    remaining: int
    introduced: int
    repairs: int
    extraneous: int
    idp: int
    ida: int
    changing: int | None = None
    changing_wrong: int | None = None
    costly: int | None = None
    costly_wrong: int | None = None

    def percent(self, group: str) -> float | None:
        n = self.injected[group]
        return None if n == 0 else 100.0 * self.still_wrong[group] / n

    @property
    def fixed(self) -> int:
        return sum(self.injected.values()) - sum(self.still_wrong.values())

    @property
    def ue(self) -> float | None:
        return None if self.fixed <= 0 else self.repairs / self.fixed


def score(truth: Domain, injected: Sequence[Entry], final: Domain, repairs: Sequence[RepairMade],
          said_right_before: bool, right_before: bool, said_right_after: bool,
          changing: Sequence[Entry] | None = None, costly: Sequence[Entry] | None = None) -> Score:
    """``changing``, ``costly``: the injected entries that change S on their own, and of those
    the ones that cost something under D* (``harness.changes_plan``), when known."""
    wrong_at_end = {e for e, _, _ in differences(final, truth)}
    inj = set(injected)
    count = {g: sum(1 for e in injected if e.group == g) for g in GROUPS}
    still = {g: sum(1 for e in injected if e.group == g and e in wrong_at_end) for g in GROUPS}
    extraneous = sum(1 for r in repairs if abs(r.after - value_of(truth, r.entry)) > 1e-9 * max(1.0, abs(r.after)))
    return Score(
        injected=count, still_wrong=still, remaining=len(wrong_at_end),
        introduced=len(wrong_at_end - inj), repairs=len(repairs), extraneous=extraneous,
        idp=int(said_right_before == right_before), ida=int(said_right_after == (not wrong_at_end)),
        changing=None if changing is None else len(changing),
        changing_wrong=None if changing is None else sum(1 for e in changing if e in wrong_at_end),
        costly=None if costly is None else len(costly),
        costly_wrong=None if costly is None else sum(1 for e in costly if e in wrong_at_end),
    )


@dataclass(frozen=True)
class RunRow:
    """One CSV row of ``cemrs study`` (and of the console's study mode)."""

    scenario: str
    kind: str
    explainer: str
    operator: str
    seed: int
    threshold: float
    robot_errors: int
    task_errors: int
    speed_errors: int
    RTE: float | None  # noqa: N815 - the paper's names
    TRE: float | None  # noqa: N815
    RSE: float | None  # noqa: N815
    remaining: int
    introduced: int
    repairs: int
    extraneous: int
    UE: float | None  # noqa: N815
    IDP: int | None  # noqa: N815
    IDA: int | None  # noqa: N815
    foils: int
    words: float | None = None  # mean words per explanation
    critical: float | None = None  # mean critical factors per explanation
    changing: int | None = None  # injected errors that change S on their own
    changing_wrong: int | None = None  # of those, still wrong at the end
    costly: int | None = None  # of the changing ones, those whose plan D* scores differently
    costly_wrong: int | None = None  # of those, still wrong at the end
    error: str = ""
    # after ``error``, so that the columns before it keep their places in the CSV
    fixed_after: str = ""  # injected errors right after 0, 1, ..., foils questions: "0;2;2;3"

    @classmethod
    def of(cls, s: Score, *, scenario: str, kind: str, explainer: str, operator: str, seed: int,
           threshold: float, foils: int, words: float | None = None, critical: float | None = None,
           fixed_after: Sequence[int] | None = None) -> RunRow:
        """``fixed_after``: the injected errors right after each number of questions, from 0 to ``foils``."""
        if fixed_after is not None and len(fixed_after) != foils + 1:
            raise ValueError(f"fixed_after has {len(fixed_after)} counts for {foils} questions (needs foils + 1)")
        return cls(scenario, kind, explainer, operator, seed, threshold, s.injected["robot"], s.injected["task"],
                   s.injected["speed"], s.percent("robot"), s.percent("task"), s.percent("speed"), s.remaining,
                   s.introduced, s.repairs, s.extraneous, s.ue, s.idp, s.ida, foils, words, critical,
                   s.changing, s.changing_wrong, s.costly, s.costly_wrong,
                   fixed_after="" if fixed_after is None else ";".join(str(n) for n in fixed_after))

    def fixed_by_question(self) -> list[int] | None:
        """``fixed_after`` as numbers (index k: after k questions); None when not recorded."""
        return [int(n) for n in self.fixed_after.split(";")] if self.fixed_after else None

    def as_csv(self) -> dict[str, str]:
        """Strings as the CSV holds them: fixed decimals, empty for 'not applicable'."""
        out: dict[str, str] = {}
        for k, v in asdict(self).items():
            out[k] = "" if v is None else f"{v:.4f}" if isinstance(v, float) else str(v)
        return out


COLUMNS = tuple(f.name for f in fields(RunRow))
# added after the first studies were run: a CSV without them is read with them empty
LATER_COLUMNS = ("fixed_after",)
