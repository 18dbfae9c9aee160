"""Type stub of the native module ``bench_dragon._native`` (see ``bench_dragon``)."""

import os
from typing import Any, Dict, Literal, Mapping, Optional, Tuple, TypedDict, Union

import numpy as np
import numpy.typing as npt

__version__: str
__all__ = [
    "__version__",
    "_panic_inside_guard",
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

_Config = Optional[Mapping[str, Any]]
"""A dict of TOML tables (``dragon``, ``coil``, ``turn``, ``route``, ...) or ``None`` for the contest."""

_FloatArray = npt.NDArray[np.float64]

class _Closest(TypedDict):
    benches: Tuple[int, int]
    """The pair of non-neighbouring benches, 1-based (1 = head), a < b."""
    separation_m: float
    """Their signed separation: the gap, negative when they overlap."""

class _Formation(TypedDict):
    time_s: float
    head_sigma_m: float
    """The head's arc length along the route."""
    positions_m: _FloatArray
    """``(H, 2)``: x, y of every handle."""
    velocities_m_s: _FloatArray
    """``(H, 2)``: velocity of every handle."""
    speeds_m_s: _FloatArray
    """``(H,)``: speed magnitude of every handle."""
    outlines_m: _FloatArray
    """``(B, 4, 2)``: each bench's corners, counterclockwise from front-left."""
    closest: Optional[_Closest]

def coil_table(config: _Config = None) -> Tuple[_FloatArray, _FloatArray, _FloatArray]:
    """Question 1: ``(times_s, positions, speeds)`` along the coil-in spiral.

    Times 0, ``coil.step_s``, ... ``coil.duration_s``; shapes ``(T,)``, ``(T, H, 2)``,
    ``(T, H)``.
    """

def turn_table(config: _Config = None) -> Tuple[_FloatArray, _FloatArray, _FloatArray]:
    """Question 4: ``(times_s, positions, speeds)`` through the S-curve turnaround.

    t = 0 when the head starts the turn; times ``turn.from_s`` ... ``turn.to_s`` every
    ``turn.step_s``.
    """

def formation(
    t_s: float, config: _Config = None, motion: Literal["coil", "route"] = "coil"
) -> _Formation:
    """The whole dragon at time ``t_s`` of the coil-in motion or of the route in force."""

def collide(config: _Config = None) -> Dict[str, Any]:
    """Question 2: the document of ``dragon collide --json`` (``time_s``, ``benches``, ``head``, ...)."""

def min_pitch(config: _Config = None, scan: Optional[Mapping[str, float]] = None) -> Dict[str, Any]:
    """Question 3: the document of ``dragon min-pitch --json`` (``pitch_m``, ``head_r_m``, ``benches``, ...).

    With ``scan={"from_m", "to_m", "step_m"}``, that of ``dragon min-pitch --scan FROM:TO:STEP --json``
    (``radius_m``, ``intervals_m``, ``points``)."""

def turn(config: _Config = None) -> Dict[str, Any]:
    """Question 4: the document of ``dragon turn --json`` (``length_m``, ``radii_m``, ``angle_rad``, ``entry``, ...)."""

def max_speed(config: _Config = None) -> Dict[str, Any]:
    """Question 5: the document of ``dragon max-speed --json`` (``head_speed_m_s``, ``max_ratio``, ``time_s``, ``handle``, ...)."""

def perform(config: _Config = None) -> Dict[str, Any]:
    """The document of ``dragon perform --json`` for the route in force (``length_m``, ``segments``, ``contacts``, ...; ``venue`` with a ``[venue]``)."""

def tempo(config: _Config = None, sections: Union[int, Literal["auto"], None] = None) -> Dict[str, Any]:
    """The document of ``dragon tempo --json`` for the route in force (``time_s``, ``exact_time_s``, ``constant``, ``envelope_time_s``, ``saving``, ``profile``; ``venue`` with a ``[venue]``).

    With ``sections=K`` (1 to 12, or ``"auto"``), that of ``dragon tempo --sections K --json``
    (the fastest of at most K constant head speeds, listed in ``sections``)."""

def fit(
    config: _Config = None,
    figure: Optional[str] = None,
    lanes: int = 3,
    benches: Union[int, Literal["max"], None] = None,
    rotate: bool = False,
    entrance: bool = False,
) -> Dict[str, Any]:
    """The document of ``dragon fit --json``: the largest size of ``figure`` (``circle``, ``eight``, ``serpentine``, ``coil``, ``double-spiral``; ``None`` for the route in force) that fits ``config["venue"]`` (``fits``, ``scale``, ``rotation_deg``, ``offset``, ``margin_m``, ``message``, ...); ``benches="max"`` for the most benches instead; ``rotate=True`` searches the rotation continuously (``--rotate``); ``entrance=True`` brings the figure in through the venue's door (``--entrance``)."""

def document_json(question: str, config: _Config = None) -> str:
    """A question's document as JSON text, byte for byte what ``dragon serve`` answers at ``/api/<question>``."""

def route_table(config: _Config = None) -> Tuple[_FloatArray, _FloatArray, _FloatArray]:
    """``(times_s, positions, speeds)`` over the span ``perform`` analyses, every ``route.step_s``."""

def load_config(path: Union[str, "os.PathLike[str]"]) -> Dict[str, Any]:
    """Read a TOML configuration file into a ``config`` dict, checked as the CLI checks it."""

def parse_config(toml_text: str) -> Dict[str, Any]:
    """Parse TOML configuration text into a ``config`` dict, checked as the CLI checks it."""

def _panic_inside_guard() -> None:
    """Test hook: raises ``RuntimeError`` from a caught Rust panic."""
