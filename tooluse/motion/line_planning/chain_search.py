"""The steps of the chain search of :func:`tooluse.motion.line_planning.chain_planner.plan_path`.

- :func:`path_waypoints`: path times evenly spaced so no step exceeds a
  translation or a rotation;
- :func:`carry`: a configuration moved from one waypoint to the next by the
  minimum-norm projection, the interval halved where a joint would jump;
- :func:`expand`: the candidates of the next layer: every kept configuration
  carried, then branched along the next pose's self-motion;
- :func:`penalties`: the cost of being at a configuration (near a limit, near a
  singularity), batched over a layer;
- :func:`spread_subset`: the beam: the cheapest of each neighbourhood, thinned
  by farthest-point sampling so it covers the self-motion.
"""

from __future__ import annotations

import math
from typing import NamedTuple

import numpy as np
from numpy.typing import NDArray

from tooluse.geometry import so3_log
from tooluse.motion.model import KinematicModel
from tooluse.motion.paths import CartesianPath
from tooluse.motion.line_planning.self_motion import null_direction, project_to_pose

__all__ = ["Candidates", "carry", "expand", "path_waypoints", "penalties", "spread_subset"]

Via = list[tuple[float, NDArray[np.float64]]]
"""``(path phase, q)`` points between two layers (the halved intervals of :func:`carry`)."""


def path_waypoints(
    path: CartesianPath, position_step: float, rotation_step: float, samples: int = 64
) -> tuple[list[float], list[NDArray[np.float64]]]:
    """``(phases, poses)``: path times evenly spaced so no step exceeds either step size."""
    duration = float(path.duration)
    fine = [path.pose(duration * i / samples) for i in range(samples + 1)]
    dist = sum(float(np.linalg.norm(b[:3, 3] - a[:3, 3])) for a, b in zip(fine, fine[1:]))
    angle = sum(float(np.linalg.norm(so3_log(b[:3, :3] @ a[:3, :3].T))) for a, b in zip(fine, fine[1:]))
    m = max(1, math.ceil(max(dist / position_step, angle / rotation_step)))
    phases = [duration * k / m for k in range(m + 1)]
    return phases, [np.asarray(path.pose(t), dtype=float) for t in phases]


def carry(
    model: KinematicModel, q: NDArray[np.float64], path: CartesianPath, a: float, b: float,
    max_step: float, lo: NDArray[np.float64], hi: NDArray[np.float64], depth: int = 3,
) -> Via | None:
    """``q`` (on the path at phase ``a``) carried to phase ``b`` by projection: the
    ``(phase, q)`` points ending at ``b``, halving the interval (``depth`` times at
    most) where one projection would move a joint more than ``max_step``; ``None``
    when it leaves ``[lo, hi]`` or does not converge."""
    out = project_to_pose(model, q, np.asarray(path.pose(b), dtype=float))
    if out is not None and float(np.abs(out - q).max()) <= max_step:
        return None if np.count_nonzero(out < lo) or np.count_nonzero(out > hi) else [(b, out)]
    if depth == 0:
        return None
    mid = 0.5 * (a + b)
    first = carry(model, q, path, a, mid, max_step, lo, hi, depth - 1)
    if first is None:
        return None
    rest = carry(model, first[-1][1], path, mid, b, max_step, lo, hi, depth - 1)
    return None if rest is None else first + rest


class Candidates(NamedTuple):
    """The next layer's candidates, one row each."""

    qs: NDArray[np.float64]
    travel: NDArray[np.float64]
    """The parent's cost plus the joint travel to the candidate (rad)."""
    parents: NDArray[np.int64]
    vias: list[Via]


def expand(
    model: KinematicModel,
    layer: NDArray[np.float64],
    costs: NDArray[np.float64],
    path: CartesianPath,
    a: float,
    b: float,
    lo: NDArray[np.float64],
    hi: NDArray[np.float64],
    max_step: float,
    null_step: float,
    branches: int,
) -> Candidates:
    """Every configuration of ``layer`` (at phase ``a``) carried to phase ``b`` and
    branched ``branches`` times each way by ``null_step`` along that pose's self-motion."""
    T = np.asarray(path.pose(b), dtype=float)
    qs: list[NDArray[np.float64]] = []
    travel: list[float] = []
    parents: list[int] = []
    vias: list[Via] = []
    for i, q_prev in enumerate(layer):
        carried = carry(model, q_prev, path, a, b, max_step, lo, hi)
        if carried is None:
            continue
        cost = float(costs[i])
        last = q_prev
        for _, q_c in carried:
            d = q_c - last
            cost += math.sqrt(float(d @ d))
            last = q_c
        via = carried[:-1]
        qs.append(last)
        travel.append(cost)
        parents.append(i)
        vias.append(via)
        n0, _ = null_direction(model, last)
        for sign in (1.0, -1.0):
            q_b, n, extra = last, n0, 0.0
            for k in range(branches):
                if k:
                    n_new, _ = null_direction(model, q_b)
                    n = n_new if float(n_new @ n) >= 0.0 else -n_new
                nxt = project_to_pose(model, q_b + (sign * null_step) * n, T)
                if nxt is None or np.count_nonzero(nxt < lo) or np.count_nonzero(nxt > hi):
                    break
                d = nxt - q_b
                extra += math.sqrt(float(d @ d))
                q_b = nxt
                qs.append(q_b)
                travel.append(cost + extra)
                parents.append(i)
                vias.append(via)
    n_dofs = layer.shape[1]
    return Candidates(
        np.array(qs).reshape(-1, n_dofs), np.array(travel), np.array(parents, dtype=np.int64), vias
    )


def penalties(
    model: KinematicModel,
    qs: NDArray[np.float64],
    lower: NDArray[np.float64],
    upper: NDArray[np.float64],
    limit_zone: float,
    limit_weight: float,
    sigma_zone: float,
    sigma_weight: float,
) -> NDArray[np.float64]:
    """Per configuration: ``limit_weight Σ_i (1 − d_i/limit_zone)₊²`` (``d_i`` the distance
    to joint i's nearer limit) ``+ sigma_weight (1 − σ_min/sigma_zone)₊²`` (``σ_min`` of J)."""
    d = np.minimum(qs - lower, upper - qs)
    x = np.maximum(0.0, 1.0 - d / limit_zone)
    cost = limit_weight * np.einsum("ij,ij->i", x, x)
    if sigma_weight > 0.0 and len(qs):
        Js = np.array([model.jacobian(q) for q in qs])
        s_min = np.linalg.svd(Js, compute_uv=False)[:, -1]
        y = np.maximum(0.0, 1.0 - s_min / sigma_zone)
        cost = cost + sigma_weight * y * y
    return cost


def spread_subset(qs: NDArray[np.float64], costs: NDArray[np.float64], width: int, merge: float) -> list[int]:
    """Indices of at most ``width`` configurations: the cheapest of each ``merge``
    neighbourhood (max norm), thinned by farthest-point sampling from the cheapest,
    so the beam covers the self-motion instead of crowding at its cheapest point."""
    if len(qs) == 0:
        return []
    order = np.argsort(costs, kind="stable")
    pts = qs[order]
    dist = np.abs(pts[:, None, :] - pts[None, :, :]).max(axis=2)
    kept: list[int] = []
    for i in range(len(pts)):
        if not kept or float(dist[i, kept].min()) >= merge:
            kept.append(i)
    if len(kept) > width:
        sub = dist[np.ix_(kept, kept)]
        chosen = [0]
        near = sub[0].copy()
        while len(chosen) < width:
            j = int(np.argmax(near))
            chosen.append(j)
            near = np.minimum(near, sub[j])
        kept = [kept[j] for j in chosen]
    return [int(order[i]) for i in kept]
