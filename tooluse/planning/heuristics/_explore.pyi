"""Types of the compiled relaxed exploration (``_explore.c``)."""

from collections.abc import Sequence

class Explorer:
    def __init__(self, pre_of: Sequence[Sequence[int]], add: Sequence[Sequence[int]],
                 op_cost: Sequence[int]) -> None: ...
    def run(self, state: bytes, additive: bool, is_goal: bytes, remaining: int
            ) -> tuple[list[float], list[int]]: ...
    def plan(self, state: bytes, is_goal: bytes, remaining: int, goals: tuple[int, ...]
             ) -> tuple[list[int], list[int]] | None: ...
