"""Types of the compiled relaxed exploration (``_explore.c``)."""

from collections.abc import Sequence
from typing import Literal, overload

class Explorer:
    def __init__(self, pre_of: Sequence[Sequence[int]], add: Sequence[Sequence[int]],
                 op_cost: Sequence[int], owner: Sequence[int] | None = None) -> None: ...
    def run(self, state: bytes, additive: bool, is_goal: bytes, remaining: int
            ) -> tuple[list[float], list[int]]: ...
    @overload
    def plan(self, state: bytes, is_goal: bytes, remaining: int, goals: tuple[int, ...],
             preferred: Literal[False] = False) -> tuple[list[int], list[int]] | None: ...
    @overload
    def plan(self, state: bytes, is_goal: bytes, remaining: int, goals: tuple[int, ...],
             preferred: Literal[True]
             ) -> tuple[list[int], list[int], list[int], list[int]] | None: ...
