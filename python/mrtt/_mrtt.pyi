"""Type stubs of the compiled extension mrtt._mrtt (re-exported by the package mrtt)."""

import os
import pathlib
from collections.abc import Sequence
from typing import Any, Union

import numpy as np
import numpy.typing as npt

__version__: str

InstanceSource = Union["Instance", dict[str, Any], str, os.PathLike[str]]
ScenarioSource = Union[dict[str, Any], str, os.PathLike[str]]
SensorChoice = Union[str, Sequence[str]]
MemorySize = Union[int, str, None]  # bytes, or a size such as "4G"; None: half the physical memory

class LimitExceeded(ValueError):
    """A request refused because it is larger than a limit allows; raise the limit or ask for less."""

    keyword: str  # the keyword argument that raises the limit: "max_memory" or "max_combinations"
    needed: float  # what the request needs, in bytes or assignments
    limit: float  # the limit it was refused at

class SolverError(RuntimeError):
    """The MILP solver failed on valid input."""

class Instance:
    """One planning step: robots with their sensors and actions, and the targets' estimates."""

    def __init__(self, source: InstanceSource) -> None: ...
    @property
    def team_size(self) -> int: ...
    @property
    def dt(self) -> float: ...
    @property
    def metric(self) -> str: ...
    @property
    def num_robots(self) -> int: ...
    @property
    def num_targets(self) -> int: ...
    @property
    def sensing_regions(self) -> list[tuple[float, float]]: ...
    @property
    def unicycle(self) -> str: ...
    def to_json(self) -> str: ...
    def to_dict(self) -> dict[str, Any]: ...

def random_instance(
    robots: int,
    targets: int,
    team_size: int = 1,
    *,
    sensor: SensorChoice = "default",
    seed: int = 1,
    world: float = 10.0,
) -> Instance: ...

class TeamAssignment:
    """One target's team, with each member's action."""

    @property
    def target(self) -> int: ...
    @property
    def robots(self) -> list[int]: ...
    @property
    def actions(self) -> list[int]: ...
    @property
    def quality(self) -> float: ...

class Result:
    """What an algorithm assigned; to_dict() is `mrtt solve --format json`."""

    @property
    def algorithm(self) -> str: ...
    @property
    def team_size(self) -> int: ...
    @property
    def value(self) -> float: ...
    @property
    def seconds(self) -> float: ...
    @property
    def relaxed(self) -> bool: ...
    @property
    def proven_optimal(self) -> bool | None: ...
    @property
    def gap(self) -> float | None: ...
    @property
    def quality_table(self) -> str: ...
    @property
    def teams(self) -> list[TeamAssignment]: ...
    @property
    def idle_robots(self) -> list[int]: ...
    @property
    def uncovered_targets(self) -> list[int]: ...
    @property
    def uncovered_reasons(self) -> dict[int, str]: ...
    @property
    def backups(self) -> list[Backup]: ...
    @property
    def robustness(self) -> Robustness | None: ...
    @property
    def network(self) -> NetworkReport | None: ...
    def to_json(self) -> str: ...
    def to_dict(self) -> dict[str, Any]: ...

def solve(
    instance: InstanceSource,
    algorithm: str = "greedy",
    *,
    threads: int = 1,
    time_limit: float | None = None,
    max_combinations: float = 1e9,
    seed: int = 1,
    max_memory: MemorySize = None,
    communication: dict[str, Any] | None = None,
    attacks: int | None = None,
    max_evaluations: float = 1e7,
    quality_table: str = "auto",
    max_input_size: MemorySize = None,
    max_removal_sets: float = 1e6,
) -> Result: ...

class QualityTable:
    """w(S, j) and the best joint actions; T = C(N, n) teams, M targets."""

    @property
    def team_size(self) -> int: ...
    @property
    def num_robots(self) -> int: ...
    @property
    def num_targets(self) -> int: ...
    @property
    def num_teams(self) -> int: ...
    @property
    def teams(self) -> npt.NDArray[np.int32]:
        """(T, n), read-only."""
    @property
    def actions(self) -> npt.NDArray[np.int32]:
        """(T, M, n), read-only."""
    @property
    def w(self) -> npt.NDArray[np.float64]:
        """(T, M), read-only."""

def quality_table(instance: InstanceSource, *, threads: int = 1, max_memory: MemorySize = None) -> QualityTable: ...

class Simulation:
    """A finished closed-loop run: T + 1 records, N robots, M targets."""

    @property
    def time(self) -> npt.NDArray[np.float64]:
        """(T+1,)"""
    @property
    def truth(self) -> npt.NDArray[np.float64]:
        """(T+1, M, 2)"""
    @property
    def estimate(self) -> npt.NDArray[np.float64]:
        """(T+1, M, 2)"""
    @property
    def covariance(self) -> npt.NDArray[np.float64]:
        """(T+1, M, 2, 2)"""
    @property
    def poses(self) -> npt.NDArray[np.float64]:
        """(T+1, N, 3): x, y, theta."""
    @property
    def status(self) -> npt.NDArray[np.int8]:
        """(T+1, N): mrtt.RobotStatus codes."""
    @property
    def action(self) -> npt.NDArray[np.int32]:
        """(T+1, N): executed action index, -1 for none."""
    @property
    def target(self) -> npt.NDArray[np.int32]:
        """(T+1, N): the target of the robot's team, -1 for none."""
    @property
    def planned_value(self) -> npt.NDArray[np.float64]:
        """(T+1,)"""
    @property
    def planning_seconds(self) -> npt.NDArray[np.float64]:
        """(T+1,)"""
    @property
    def beliefs(self) -> npt.NDArray[np.float64]:
        """(T+1, N, M, 2): each robot's own estimates (the team's without a radio)."""
    @property
    def belief_covariances(self) -> npt.NDArray[np.float64]:
        """(T+1, N, M, 2, 2)"""
    @property
    def spread(self) -> npt.NDArray[np.float64]:
        """(T+1, M): the largest distance between two robots' estimates."""
    @property
    def rounds(self) -> npt.NDArray[np.int64]:
        """(T+1,): the planners' rounds, 0 without a radio."""
    @property
    def bytes(self) -> npt.NDArray[np.int64]:
        """(T+1,): all bytes sent, 0 without a radio."""
    @property
    def steps(self) -> int: ...
    @property
    def scenario(self) -> dict[str, Any]: ...
    @property
    def summary(self) -> dict[str, float]: ...
    def save(self, directory: str | os.PathLike[str], *, force: bool = False) -> list[pathlib.Path]: ...

def simulate(
    scenario: ScenarioSource = "paper-sufficient",
    *,
    seed: int | None = None,
    steps: int | None = None,
    algorithm: str | None = None,
    association: str | None = None,
    threads: int = 1,
    max_memory: MemorySize = None,
    max_input_size: MemorySize = None,
    max_evaluations: float = 1e7,
) -> Simulation: ...

def simulate_trials(
    scenario: ScenarioSource = "paper-sufficient",
    *,
    trials: int,
    algorithms: Sequence[str] | None = None,
    associations: Sequence[str] | None = None,
    seed: int | None = None,
    steps: int | None = None,
    shard: tuple[int, int] = (0, 1),
    threads: int = 1,
    max_memory: MemorySize = None,
    max_input_size: MemorySize = None,
    max_evaluations: float = 1e7,
) -> list[dict[str, Any]]: ...

def compare(
    *,
    preset: str | None = None,
    team_size: int | None = None,
    targets: Sequence[int] | None = None,
    trials: int | None = None,
    algorithms: Sequence[str] | None = None,
    sensor: SensorChoice = "default",
    seed: int = 1,
    threads: int = 1,
    shard: tuple[int, int] = (0, 1),
    max_combinations: float = 1e9,
    time_limit: float | None = None,
    max_memory: MemorySize = None,
    out: str | os.PathLike[str] | None = None,
    force: bool = False,
    attacks: Sequence[int] | None = None,
    spare_robots: int | None = None,
    comm_range: Sequence[float] | None = None,
    drop: Sequence[float] | None = None,
    hops: Sequence[int | None] | None = None,
    max_evaluations: float | None = None,
    max_removal_sets: float | None = None,
) -> list[dict[str, Any]]: ...

class Backup:
    """A robot beyond a covered target's primary team."""

    @property
    def target(self) -> int: ...
    @property
    def robot(self) -> int: ...
    @property
    def action(self) -> int: ...

class Robustness:
    """A plan's worst case under `attacks` robot failures (Result.robustness)."""

    @property
    def attacks(self) -> int: ...
    @property
    def robust_value(self) -> float: ...
    @property
    def attack(self) -> list[int]: ...
    @property
    def attack_exact(self) -> bool: ...
    @property
    def value_no_failure(self) -> float: ...

class Attack:
    """Robots removed from a plan and its summed quality without them."""

    @property
    def robots(self) -> list[int]: ...
    @property
    def value(self) -> float: ...

def robust_value(instance: InstanceSource, plan: Result, attacks: int, *, max_combinations: float = 1e9) -> Attack: ...
def greedy_attack(instance: InstanceSource, plan: Result, attacks: int) -> Attack: ...

class NetworkReport:
    """What a decentralized assignment cost the radio (Result.network)."""

    @property
    def rounds(self) -> int: ...
    @property
    def diameter(self) -> int | None: ...
    @property
    def broadcasts(self) -> int: ...
    @property
    def deliveries(self) -> int: ...
    @property
    def bytes(self) -> int: ...
    @property
    def evaluations_max(self) -> int: ...
    @property
    def evaluations_total(self) -> int: ...
    @property
    def duplicated_robots(self) -> list[int]: ...
    @property
    def undecided_robots(self) -> list[int]: ...
    @property
    def unmatched_robots(self) -> list[int]: ...

class RobotPlanner:
    """One robot's planner of a decentralized assignment; the transport is the caller's."""

    def __init__(
        self,
        algorithm: str,
        step: InstanceSource,
        robot: int,
        *,
        num_robots: int | None = None,
        hops: int | None = None,
        max_rounds: int | None = None,
        drop_probability: float = 0.0,
    ) -> None: ...
    def outbox(self) -> bytes | None: ...
    def receive(self, message: bytes) -> None: ...
    @property
    def robot(self) -> int: ...
    @property
    def decided(self) -> bool: ...
    @property
    def decision(self) -> dict[str, Any] | None: ...
    @property
    def decided_round(self) -> int: ...
    @property
    def timed_out(self) -> bool: ...
    @property
    def evaluations(self) -> int: ...

class Tracks:
    """The live tracks (tentative and confirmed) in order of id: n tracks."""

    @property
    def ids(self) -> npt.NDArray[np.int64]:
        """(n,)"""
    @property
    def status(self) -> npt.NDArray[np.str_]:
        """(n,): "tentative" or "confirmed"."""
    @property
    def means(self) -> npt.NDArray[np.float64]:
        """(n, 2)"""
    @property
    def covariances(self) -> npt.NDArray[np.float64]:
        """(n, 2, 2)"""
    @property
    def hits(self) -> npt.NDArray[np.int64]:
        """(n,)"""
    @property
    def misses(self) -> npt.NDArray[np.int64]:
        """(n,)"""
    @property
    def birth_times(self) -> npt.NDArray[np.float64]:
        """(n,)"""
    def __len__(self) -> int: ...

class Tracker:
    """The tracker of unlabelled detections (docs/tracking.md), as ``mrtt track`` runs it."""

    def __init__(
        self,
        settings: dict[str, Any] | str | os.PathLike[str] | None = None,
        *,
        association: str | None = None,
        **fields: Any,
    ) -> None: ...
    def update(
        self,
        stamp: float,
        pose: Sequence[float] | npt.ArrayLike,
        sensor: str,
        detections: Sequence[Sequence[float]] | npt.ArrayLike,
        *,
        robot: int = 0,
        max_range: float = ...,
        fov: float = ...,
    ) -> dict[str, Any]: ...
    def step(self, stamp: float, scans: list[dict[str, Any]]) -> dict[str, Any]: ...
    @property
    def tracks(self) -> Tracks: ...
    @property
    def time(self) -> float: ...
    @property
    def association(self) -> str: ...
