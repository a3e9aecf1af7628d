"""Scan-to-map matching: corrects the odometry's guess of the sensor pose against the map being built.

The map's surface is the mean return position of each occupied cell, with a normal from its nearest
neighbours (principal axes). Point-to-line ICP (scipy's k-d tree for the association, Gauss-Newton with
Cauchy weights for the step) moves the pose so that the scan's returns lie on that surface, regularised by a
prior that keeps the pose near the odometry guess in directions the scan cannot observe (a long corridor).
A correction is only accepted when enough returns match and it stays within what odometry noise can explain.
"""
import math
from dataclasses import dataclass

import numpy as np
from scipy.spatial import cKDTree


@dataclass
class MatcherParams:
    max_iterations: int = 15
    sigma: float = 0.02             # m, spread of the returns about the surface (Cauchy scale)
    max_distance: float = 0.2       # m, returns farther from the map are unexplored space, left out
    min_inliers: int = 60           # returns that must match for a correction
    min_inlier_ratio: float = 0.5   # of the usable returns
    min_map_points: int = 150       # a younger map is left to odometry: matches against it are unreliable
    normal_neighbours: int = 6      # map points that give a surface point its normal
    normal_radius: float = 0.2      # m, farther neighbours do not count
    max_flatness: float = 0.3       # smaller / larger principal spread above this: no usable normal
    prior_xy: float = 0.02          # m, odometry's standard deviation over one scan
    prior_yaw: float = 0.02         # rad
    max_correction_xy: float = 0.3  # m, larger corrections are rejected as mismatches
    max_correction_yaw: float = 0.3  # rad
    convergence: float = 1e-4       # m (and rad): stop when a step is smaller

    def validate(self):
        for name in ("sigma", "max_distance", "min_inlier_ratio", "normal_radius", "max_flatness", "prior_xy",
                     "prior_yaw", "max_correction_xy", "max_correction_yaw", "convergence"):
            if not getattr(self, name) > 0.0:
                raise ValueError("scan matcher parameter %s must be positive, got %r" % (name, getattr(self, name)))
        if self.max_iterations < 1 or self.min_inliers < 3 or self.normal_neighbours < 3 or self.min_map_points < 3:
            raise ValueError("scan matcher needs max_iterations >= 1, min_inliers, min_map_points and "
                             "normal_neighbours >= 3")


@dataclass
class MatchResult:
    pose: tuple          # the corrected sensor pose, or the guess when not accepted
    accepted: bool
    inliers: int
    rms: float           # m, RMS distance of the inlier returns to the surface
    reason: str = ""


def transform(points, pose):
    c, s = math.cos(pose[2]), math.sin(pose[2])
    return np.stack([pose[0] + c * points[:, 0] - s * points[:, 1], pose[1] + s * points[:, 0] + c * points[:, 1]],
                    axis=1)


def surface_normals(points, surface, tree, neighbours, radius, max_flatness):
    """Unit normals at `points` of the surface (the points in `tree`) from the principal axes of their nearest
    surface neighbours; usable is False where too few neighbours lie within the radius or they spread as much
    across as along (a corner)."""
    k = min(neighbours, len(surface))
    dist, idx = tree.query(points, k=k, distance_upper_bound=radius)
    dist, idx = dist.reshape(len(points), k), idx.reshape(len(points), k)
    near = np.isfinite(dist)
    idx = np.where(near, idx, 0)
    count = near.sum(axis=1)
    nb = surface[idx] * near[..., None]
    mean = nb.sum(axis=1) / np.maximum(count, 1)[:, None]
    dev = (surface[idx] - mean[:, None, :]) * near[..., None]
    cxx = (dev[..., 0] ** 2).sum(axis=1)
    cyy = (dev[..., 1] ** 2).sum(axis=1)
    cxy = (dev[..., 0] * dev[..., 1]).sum(axis=1)
    # Eigenvalues of [[cxx, cxy], [cxy, cyy]]; the normal is across the major axis.
    half_trace = 0.5 * (cxx + cyy)
    spread = np.sqrt((0.5 * (cxx - cyy)) ** 2 + cxy ** 2)
    major, minor = half_trace + spread, half_trace - spread
    axis = 0.5 * np.arctan2(2.0 * cxy, cxx - cyy)
    normals = np.stack([-np.sin(axis), np.cos(axis)], axis=1)
    usable = (count >= 3) & (major > 0.0) & (minor <= max_flatness * np.maximum(major, 1e-12))
    return normals, usable


class ScanMatcher:
    def __init__(self, params=None):
        self.params = params or MatcherParams()
        self.params.validate()

    def match(self, surface, points, guess):
        """Matches returns `points` ((N, 2), sensor frame) against the map's surface points ((M, 2), world
        frame) starting from the sensor pose `guess` (x, y, yaw)."""
        p = self.params
        points = np.asarray(points, dtype=np.float64).reshape(-1, 2)
        surface = np.asarray(surface, dtype=np.float64).reshape(-1, 2)
        if points.shape[0] < p.min_inliers:
            return MatchResult(tuple(guess), False, 0, float("nan"), "too few returns")
        if surface.shape[0] < p.min_map_points:
            return MatchResult(tuple(guess), False, 0, float("nan"), "too little map around the guess")
        tree = cKDTree(surface)
        px, py = points[:, 0], points[:, 1]
        # Normals only where returns can land within the accepted correction.
        reach, _ = cKDTree(transform(points, guess)).query(surface, distance_upper_bound=p.max_distance +
                                                           p.max_correction_xy)
        candidates = np.nonzero(np.isfinite(reach))[0]
        normals = np.zeros_like(surface)
        usable = np.zeros(surface.shape[0], dtype=bool)
        normals[candidates], usable[candidates] = surface_normals(
            surface[candidates], surface, tree, p.normal_neighbours, p.normal_radius, p.max_flatness)

        prior = np.array([1.0 / p.prior_xy ** 2, 1.0 / p.prior_xy ** 2, 1.0 / p.prior_yaw ** 2])
        guess_v = np.asarray(guess, dtype=np.float64)
        pose = guess_v.copy()
        inliers = 0
        residual = np.zeros(0)
        for _ in range(p.max_iterations):
            c, s = math.cos(pose[2]), math.sin(pose[2])
            world = transform(points, pose)
            dist, idx = tree.query(world, distance_upper_bound=p.max_distance)
            inl = np.isfinite(dist)
            inl[inl] = usable[idx[inl]]
            inliers = int(np.count_nonzero(inl))
            if inliers < p.min_inliers:
                break
            n = normals[idx[inl]]
            residual = np.sum(n * (world[inl] - surface[idx[inl]]), axis=1)
            lever_x = -s * px[inl] - c * py[inl]  # d(world)/d(yaw)
            lever_y = c * px[inl] - s * py[inl]
            jac = np.stack([n[:, 0], n[:, 1], n[:, 0] * lever_x + n[:, 1] * lever_y], axis=1)
            weight = 1.0 / (1.0 + (residual / p.sigma) ** 2) / p.sigma ** 2
            offset = pose - guess_v
            offset[2] = math.remainder(offset[2], 2 * math.pi)
            hessian = (jac * weight[:, None]).T @ jac + np.diag(prior)
            gradient = jac.T @ (weight * residual) + prior * offset
            step = -np.linalg.solve(hessian, gradient)
            pose += step
            if np.max(np.abs(step)) < p.convergence:
                break

        rms = float(np.sqrt(np.mean(residual ** 2))) if residual.size else float("nan")
        if inliers < p.min_inliers or inliers < p.min_inlier_ratio * points.shape[0]:
            return MatchResult(tuple(guess), False, inliers, rms, "too few returns match the map")
        correction_xy = math.hypot(pose[0] - guess[0], pose[1] - guess[1])
        correction_yaw = abs(math.remainder(pose[2] - guess[2], 2 * math.pi))
        if correction_xy > p.max_correction_xy or correction_yaw > p.max_correction_yaw:
            return MatchResult(tuple(guess), False, inliers, rms, "correction too large")
        return MatchResult((float(pose[0]), float(pose[1]), math.remainder(pose[2], 2 * math.pi)), True,
                           inliers, rms)
