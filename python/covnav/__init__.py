"""covnav from Python: prediction, collision risk, planning and the navigation loop.

A thin layer over the C++ library (docs/python.md). Arrays are float64 NumPy arrays in metres,
seconds and radians, world frame. Invalid input raises covnav.Error, a ValueError, with the
library's message.
"""

from ._covnav import (  # noqa: F401
    Error,
    NavigationCycle,
    NavigationLoop,
    PlanningWorld,
    Planner,
    PlanResult,
    Prediction,
    Predictor,
    annulus_bound,
    data_root,
    disc_probability,
    half_plane_bound,
    models_dir,
    predictors,
    read_tracks,
    restart_random_seed,
    synthetic_recording,
    synthetic_walkers,
)

__all__ = [
    "Error",
    "NavigationCycle",
    "NavigationLoop",
    "PlanningWorld",
    "Planner",
    "PlanResult",
    "Prediction",
    "Predictor",
    "annulus_bound",
    "data_root",
    "disc_probability",
    "half_plane_bound",
    "models_dir",
    "predictors",
    "read_tracks",
    "restart_random_seed",
    "synthetic_recording",
    "synthetic_walkers",
]
