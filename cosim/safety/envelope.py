"""The safety envelope: the numbers the planner, the filter, the report and the departure
check must agree on, built once from ``scenario.toml`` (docs/scenarios.md, "The safety
envelope").

Every value has one key in ``scenario.toml`` (:data:`SOURCE_KEYS`); the loader builds the
envelope from the validated ``[cbf]`` and ``[planner]`` tables and hands it on: the
planner gets the filter's barrier (:meth:`SafetyEnvelope.planner_barrier`), the departure
guard its brake, gap and abreast spacing, the report and the sim node ``d_min``. The
relations between the values are checked here (:meth:`SafetyEnvelope.inconsistencies`),
so a scenario whose tables disagree is refused before a run starts.
"""

from __future__ import annotations

from dataclasses import dataclass

from cbf.params import FilterParams
from cosim.safety.rule import RuleParams
from planner.parameters import FilterBarrier, PlannerParams

__all__ = ["SOURCE_KEYS", "Inconsistency", "SafetyEnvelope"]

# field -> the scenario.toml key (or keys) it is read from, the one place it is set
SOURCE_KEYS: dict[str, tuple[str, ...]] = {
    "d_min": ("cbf.d_min",),
    "margin": ("cbf.margin",),
    "braking_decel": ("cbf.braking_decel",),
    "barrier_offset": ("cbf.barrier_offset",),
    "distance_floor": ("cbf.distance_floor",),
    "cone_heading_tol": ("cbf.cone_heading_tol",),
    "cone_opposing_tol": (),  # a constant of the filter's kernel, not a key
    "stop_decel": ("planner.a_min",),
    "vehicle_length": ("planner.vehicle_length",),
    "standstill_gap": ("planner.standstill_gap",),
    "conflict_distance": ("planner.vehicle_width", "planner.lateral_margin"),
    "lateral_clearance": ("safety.lateral_clearance",),
    "look_ahead": ("safety.look_ahead",),
}
# [safety] is optional in scenario.toml: a missing key takes its default
SAFETY_DEFAULTS = {"lateral_clearance": 0.5, "look_ahead": 40.0}


@dataclass(frozen=True)
class Inconsistency:
    """Two parts of the envelope that disagree: the keys involved and what was expected."""

    keys: tuple[str, ...]
    message: str


@dataclass(frozen=True)
class SafetyEnvelope:
    """What the planner, the safety filter, the report and the departure guard share.

    Parameters
    ----------
    d_min : float
        Spacing spec [m] between centres of vehicles that can meet (``cbf.d_min``):
        the filter's constraint, the report's and the sim node's count of steps below it.
    margin : float
        Distance [m] the filter's barrier adds to ``d_min`` (``cbf.margin``); the
        planner checks its crossing plans against the same barrier.
    braking_decel : float
        Closing deceleration A [m/s^2] the barrier budgets for (``cbf.braking_decel``).
    barrier_offset : float
        z0 [m] of the braking-aware barrier term (``cbf.barrier_offset``).
    distance_floor : float
        Smallest ``r - d + z0`` [m] inside the barrier's square root (``cbf.distance_floor``).
    cone_heading_tol : float
        Heading gate [rad] of the collision cone, parallel pairs (``cbf.cone_heading_tol``).
    cone_opposing_tol : float
        Heading gate [rad] of the collision cone, opposing pairs (the filter kernel's).
    stop_decel : float
        Deceleration [m/s^2] > 0 the planner stops with (``-planner.a_min``); the
        departure guard counts on it for a vehicle it inserts.
    vehicle_length : float
        Footprint length [m] the planner assumes (``planner.vehicle_length``).
    standstill_gap : float
        Bumper gap [m] behind a stopped vehicle (``planner.standstill_gap``): the planner's
        queues and the departure guard's same-lane check.
    conflict_distance : float
        Distance [m] below which two paths form a conflict area
        (``planner.vehicle_width + planner.lateral_margin``); the planner's parallel-lane
        offsets and the departure guard's abreast check use it too.
    lateral_clearance : float
        Footprint gap [m] two vehicles beside each other keep (``safety.lateral_clearance``,
        default 0.5): the rule's bound for the ``beside`` relation (:mod:`cosim.safety.rule`).
    look_ahead : float
        Length [m] of the path ahead along which the rule relates two vehicles
        (``safety.look_ahead``, default 40: the stop distance at 13.9 m/s and 3 m/s^2,
        32 m, plus ``d_min`` and a margin).
    """

    d_min: float
    margin: float
    braking_decel: float
    barrier_offset: float
    distance_floor: float
    cone_heading_tol: float
    cone_opposing_tol: float
    stop_decel: float
    vehicle_length: float
    standstill_gap: float
    conflict_distance: float
    lateral_clearance: float = SAFETY_DEFAULTS["lateral_clearance"]
    look_ahead: float = SAFETY_DEFAULTS["look_ahead"]

    @classmethod
    def from_params(
        cls,
        cbf: FilterParams,
        planner: PlannerParams,
        lateral_clearance: float = SAFETY_DEFAULTS["lateral_clearance"],
        look_ahead: float = SAFETY_DEFAULTS["look_ahead"],
    ) -> SafetyEnvelope:
        """The envelope of the validated ``[cbf]``, ``[planner]`` and ``[safety]`` tables."""
        return cls(
            d_min=cbf.d_min,
            margin=cbf.margin,
            braking_decel=cbf.braking_decel,
            barrier_offset=cbf.barrier_offset,
            distance_floor=cbf.distance_floor,
            cone_heading_tol=cbf.cone_heading_tol,
            cone_opposing_tol=cbf.cone_opposing_tol,
            stop_decel=-planner.a_min,
            vehicle_length=planner.vehicle_length,
            standstill_gap=planner.standstill_gap,
            conflict_distance=planner.vehicle_width + planner.lateral_margin,
            lateral_clearance=lateral_clearance,
            look_ahead=look_ahead,
        )

    def rule_params(self) -> RuleParams:
        """The parameters of the pair rule (:mod:`cosim.safety.rule`) this envelope sets;
        the reaction and response thresholds are the rule's defaults."""
        return RuleParams(
            d_min=self.d_min,
            lateral_clearance=self.lateral_clearance,
            look_ahead=self.look_ahead,
            braking_decel=self.braking_decel,
        )

    @property
    def barrier_distance(self) -> float:
        """d [m] of the filter's barrier, ``d_min + margin`` (the filter's ``F_DMIN`` slot)."""
        return self.d_min + self.margin

    @property
    def queue_spacing(self) -> float:
        """Centre distance [m] of two vehicles stopped one behind the other in a queue."""
        return self.vehicle_length + self.standstill_gap

    def planner_barrier(self) -> FilterBarrier:
        """The filter's set as the planner checks its crossing plans against it."""
        return FilterBarrier(
            distance=self.barrier_distance,
            braking_decel=self.braking_decel,
            offset=self.barrier_offset,
            distance_floor=self.distance_floor,
            cone_heading_tol=self.cone_heading_tol,
            cone_opposing_tol=self.cone_opposing_tol,
        )

    def inconsistencies(self) -> list[Inconsistency]:
        """Relations between the tables that the envelope needs, each one that fails.

        * the planner stops no harder than the barrier budgets for: a plan braking at
          more than A closes faster than the barrier allows and the filter overrides it;
        * vehicles stopped in a queue are outside the barrier distance;
        * ``lateral_clearance >= 0`` and ``look_ahead >= d_min``;
        * conflict areas cover the barrier distance: paths closer than ``d_min + margin``
          without a conflict area would be scheduled side by side into the filter.
        """
        out = []
        if not self.lateral_clearance >= 0.0:
            out.append(
                Inconsistency(
                    ("safety.lateral_clearance",),
                    f"safety.lateral_clearance = {self.lateral_clearance!r}: expected >= 0 m",
                )
            )
        if not self.look_ahead >= self.d_min:
            out.append(
                Inconsistency(
                    ("safety.look_ahead", "cbf.d_min"),
                    f"safety.look_ahead = {self.look_ahead!r}: expected >= cbf.d_min = "
                    f"{self.d_min!r} m (the rule relates vehicles at least d_min apart)",
                )
            )
        if self.stop_decel > self.braking_decel:
            out.append(
                Inconsistency(
                    ("planner.a_min", "cbf.braking_decel"),
                    f"planner.a_min = {-self.stop_decel!r}: expected >= -cbf.braking_decel = "
                    f"{-self.braking_decel!r} m/s^2 (the planner stops within the braking "
                    "the filter's barrier budgets for)",
                )
            )
        if self.queue_spacing < self.barrier_distance:
            out.append(
                Inconsistency(
                    ("planner.vehicle_length", "planner.standstill_gap", "cbf.d_min", "cbf.margin"),
                    "planner.vehicle_length + planner.standstill_gap = "
                    f"{self.queue_spacing:.6g} m: expected >= cbf.d_min + cbf.margin = "
                    f"{self.barrier_distance:.6g} m "
                    "(a stopped queue is outside the filter's barrier distance)",
                )
            )
        if self.conflict_distance < self.barrier_distance:
            out.append(
                Inconsistency(
                    ("planner.vehicle_width", "planner.lateral_margin", "cbf.d_min", "cbf.margin"),
                    f"planner.vehicle_width + planner.lateral_margin = "
                    f"{self.conflict_distance:.6g} m: expected >= cbf.d_min + cbf.margin = "
                    f"{self.barrier_distance:.6g} m (conflict areas cover every point within "
                    "the filter's barrier distance of another path)",
                )
            )
        return out
