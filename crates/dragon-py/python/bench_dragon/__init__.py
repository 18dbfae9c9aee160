"""Exact motion of a bench dragon (板凳龙), from the Rust engine of bench-dragon.

Every function takes ``config``: a dict with the tables and keys of the TOML configuration
file (``{"coil": {"pitch_m": 0.5}}``), or ``None`` for the contest values. Bad input raises
``ValueError`` with the command line's one-line message naming the key. The GIL is released
while the engine runs.

Tables come back as numpy float64 arrays: ``times_s`` ``(T,)``, ``positions`` ``(T, H, 2)``
in metres and ``speeds`` ``(T, H)`` in m/s, H the number of handles (224 for the contest
dragon; handle 0 is the head's front handle).

The answers of questions 2 to 5 and of a whole performance (``collide``, ``min_pitch``,
``turn``, ``max_speed``, ``perform``) come back as dicts: the same documents as
``dragon SUBCOMMAND --json``, without its ``files``; with a ``[venue]`` (the hall) in
``config``, ``perform``'s and ``tempo``'s carry its check as ``venue``, as the CLI's do.
``route_table`` tabulates the route in
force (``config["route"]``, or the contest route of question 4).
``load_config(path)`` and ``parse_config(toml_text)`` turn a TOML configuration into such a
dict, checked as the command line checks it.

``tempo`` plans the fastest head-speed schedule under handle speed and acceleration limits
(``[tempo]``): its dict is ``dragon tempo --json``'s, plus ``arrays``, the profile as numpy
arrays ``station_m``, ``time_s`` and ``head_speed_m_s``.

``fit(config, figure=None, lanes=3, benches=None, rotate=False, entrance=False)`` finds the largest size of a built-in
figure, or of the route in force, that fits the hall of ``config["venue"]``: the document of
``dragon fit --json``, without its ``files``.
"""

import numpy as _np

from ._native import (
    __version__,
    coil_table,
    collide,
    document_json,
    fit,
    formation,
    load_config,
    max_speed,
    min_pitch,
    parse_config,
    perform,
    route_table,
    turn,
    turn_table,
)
from ._native import tempo as _tempo

__all__ = [
    "__version__",
    "coil_table",
    "collide",
    "document_json",
    "fit",
    "formation",
    "load_config",
    "max_speed",
    "min_pitch",
    "parse_config",
    "perform",
    "route_table",
    "tempo",
    "turn",
    "turn_table",
]


def tempo(config=None, sections=None):
    """The tempo plan for ``config``: ``dragon tempo --json``'s document as a dict, with the
    profile also as numpy float64 arrays under ``arrays`` (``station_m``, ``time_s``,
    ``head_speed_m_s``, one entry per station).

    With ``sections=K`` (1 to 12, or ``"auto"``) the plan is the fastest of at most K
    constant head speeds, as ``dragon tempo --sections K --json``: ``sections`` lists them
    (stations, times, ``head_speed_m_s``, ``beats_per_minute``, ``binding``) and
    ``exact_time_s`` is the exact plan's time beside the sectioned ``time_s``."""
    doc = _tempo(config, sections)
    profile = doc["profile"]
    doc["arrays"] = {
        key: _np.fromiter((p[key] for p in profile), dtype=_np.float64, count=len(profile))
        for key in ("station_m", "time_s", "head_speed_m_s")
    }
    return doc
