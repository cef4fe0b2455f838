"""Hooks of the operators plugin: simulated operators ``expectant`` and ``human``."""

from __future__ import annotations

from typing import TYPE_CHECKING

from cemrs_core.plugin import OperatorSpec, hookimpl

if TYPE_CHECKING:  # every cemrs command loads this module: the operators load when made
    from cemrs_operators.expectant import Expectant
    from cemrs_operators.human import Human
    from cemrs_operators.options import ExpectantOptions, HumanOptions


# Each factory gets its options validated by the plugin manager against the descriptor's model.
def _expectant(options: ExpectantOptions, seed: int) -> Expectant:
    from cemrs_operators.expectant import Expectant

    # the expectant operator draws nothing at random: the seed changes nothing
    return Expectant(patience=options.patience, diagnose=options.diagnose)


def _human(options: HumanOptions, seed: int) -> Human:
    from cemrs_operators.human import Human

    return Human(notice=options.notice, extraneous=options.extraneous, seed=seed, patience=options.patience,
                 diagnose=options.diagnose)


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
