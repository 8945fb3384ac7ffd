"""One-call matplotlib plots (matplotlib is needed only here: ``pip install manikin[plot]``)."""

from __future__ import annotations

import numpy as np

from ._validation import float_array

__all__ = ["moments", "posture", "stick_figure"]


def _pyplot():
    try:
        import matplotlib.pyplot as plt
    except ImportError as exc:  # pragma: no cover - depends on the environment
        raise ImportError("manikin.plot needs matplotlib: pip install 'manikin[plot]'") from exc
    return plt


def moments(result, t=None, *, ax=None, joints=None):
    """Joint moments over time (N·m) of an :class:`~manikin.InverseDynamicsResult` with a frame axis.

    ``t``: times (s), default the frame index; ``joints``: names to plot, default all. Returns the axes.
    """
    moment = np.asarray(result.moment)
    if moment.ndim != 2:
        raise ValueError("moments() needs a result over frames (moment of shape (T, N))")
    x = np.arange(moment.shape[0]) if t is None else float_array(t, "t")
    if x.shape != (moment.shape[0],):
        raise ValueError(f"t has shape {x.shape}; expected ({moment.shape[0]},)")
    names = list(result.names)
    chosen = names if joints is None else list(joints)
    ax = ax or _pyplot().subplots(figsize=(7, 3.5))[1]
    for name in chosen:
        if name not in names:
            raise ValueError(f"no joint named {name!r}; the joints are {names}")
        ax.plot(x, moment[:, names.index(name)], label=name)
    ax.axhline(0.0, color="0.6", lw=0.8)
    ax.set_xlabel("time (s)" if t is not None else "frame")
    ax.set_ylabel("net joint moment (N·m, counter-clockwise +)")
    ax.legend(title="proximal joint of")
    return ax


def stick_figure(tree, theta, *, ax=None, com=True, **line):
    """Stick figure of a tree in one posture (``theta`` (N,), rad) or several ((T, N), drawn lighter to
    darker). Segments as lines from proximal to distal joint; the whole-tree COM as a cross. Returns the axes."""
    k = tree.kinematics(theta)
    if np.ndim(k.proximal) == 2:
        proximal, distal, total = k.proximal[None], k.distal[None], k.com_total[None]
    else:
        proximal, distal, total = k.proximal, k.distal, k.com_total
    ax = ax or _pyplot().subplots(figsize=(4, 5))[1]
    frames = proximal.shape[0]
    for f in range(frames):
        shade = 0.25 + 0.75 * (f + 1) / frames
        for i in range(proximal.shape[1]):
            ax.plot(
                [proximal[f, i, 0], distal[f, i, 0]],
                [proximal[f, i, 1], distal[f, i, 1]],
                "-o",
                color=(0.1, 0.3, 0.6, shade),
                ms=3,
                **line,
            )
        if com:
            ax.plot(total[f, 0], total[f, 1], "x", color=(0.8, 0.1, 0.1, shade))
    ax.set_aspect("equal")
    ax.set_xlabel("x (m, forward)")
    ax.set_ylabel("y (m, up)")
    return ax


def posture(result, *, ax=None, color=(0.1, 0.3, 0.6), label=None, **line):
    """Stick figure of a :class:`~manikin.posture.PostureResult` (or a :class:`~manikin.posture.WorkerStatics`):
    the right side solid, the left dashed, the floor, the COM (x) and the centre of pressure (^). Returns
    the axes."""
    ax = ax or _pyplot().subplots(figsize=(4, 5))[1]
    for seg, p in result.proximal.items():
        d = result.distal[seg]
        style = "--" if seg.endswith("_l") else "-"
        ax.plot([p[0], d[0]], [p[1], d[1]], style, color=color, lw=2, **line)
    ax.plot([], [], "-", color=color, label=label)
    ax.plot(*result.com, "x", color=(0.8, 0.1, 0.1))
    ax.plot(result.cop[0], 0.0, "^", color=(0.1, 0.6, 0.2))
    xs = [p[0] for p in result.proximal.values()] + [d[0] for d in result.distal.values()]
    ax.axhline(0.0, color="0.5", lw=1)
    ax.set_xlim(min(xs) - 0.3, max(xs) + 0.3)
    ax.set_aspect("equal")
    ax.set_xlabel("x (m, forward)")
    ax.set_ylabel("y (m, up)")
    return ax
