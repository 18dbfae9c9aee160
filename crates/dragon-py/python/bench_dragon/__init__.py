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
``dragon SUBCOMMAND --json``, without its ``files``. ``route_table`` tabulates the route in
force (``config["route"]``, or the contest route of question 4).
``load_config(path)`` and ``parse_config(toml_text)`` turn a TOML configuration into such a
dict, checked as the command line checks it.
"""

from ._native import (
    __version__,
    coil_table,
    collide,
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

__all__ = [
    "__version__",
    "coil_table",
    "collide",
    "formation",
    "load_config",
    "max_speed",
    "min_pitch",
    "parse_config",
    "perform",
    "route_table",
    "turn",
    "turn_table",
]
