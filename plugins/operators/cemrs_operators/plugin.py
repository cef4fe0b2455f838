"""Hooks of the operators plugin: simulated operators ``expectant`` and ``human``."""

from __future__ import annotations

from typing import TYPE_CHECKING, Any

from cemrs_core.plugin import OperatorSpec, hookimpl

if TYPE_CHECKING:  # every cemrs command loads this module: the operators load when made
    from cemrs_operators.expectant import Expectant
    from cemrs_operators.human import Human


def _expectant(options: Any, seed: int) -> Expectant:
    from cemrs_operators.expectant import Expectant
    from cemrs_operators.options import ExpectantOptions

    # the expectant operator draws nothing at random: the seed changes nothing
    opts = options if isinstance(options, ExpectantOptions) else ExpectantOptions()
    return Expectant(patience=opts.patience, diagnose=opts.diagnose)


def _human(options: Any, seed: int) -> Human:
    from cemrs_operators.human import Human
    from cemrs_operators.options import HumanOptions

    opts = options if isinstance(options, HumanOptions) else HumanOptions()
    return Human(notice=opts.notice, extraneous=opts.extraneous, seed=seed, patience=opts.patience,
                 diagnose=opts.diagnose)


@hookimpl
def cemrs_operators() -> list[OperatorSpec]:
    return [
        OperatorSpec(
            name="expectant",
            description=("knows D* and expects its plan S*; asks the foils that turn S into S*, repairs every "
                         "revealed value that differs from D*'s, and changes nothing else"),
            factory=_expectant,
            options="cemrs_operators.options:ExpectantOptions",
        ),
        OperatorSpec(
            name="human",
            description=("the expectant strategy with a person's misses and slips: notices a wrong value "
                         "with probability 'notice', 'corrects' a right one with probability 'extraneous' "
                         "(seeded)"),
            factory=_human,
            options="cemrs_operators.options:HumanOptions",
        ),
    ]
