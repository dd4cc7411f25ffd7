#!/usr/bin/python3
"""The peer's side of bench/perception: the segmentation and description steps of gpipm_perception done with
Open3D (Debian's python3-open3d) on the same scene with the same parameters, timed per stage.

Stages: read and NaN removal (not timed: ours is not timed either), crop to the workspace box, voxel
downsampling, RANSAC plane (segment_plane), points above the plane within the height range, DBSCAN clustering
(cluster_dbscan, eps = cluster tolerance), and for every cluster normals (estimate_normals, hybrid radius search)
and FPFH (compute_fpfh_feature). Open3D has no polygonal prism: "above the plane" is a signed-distance test
(the same region for a table that fills the view).

usage: open3d_pipeline.py SCENE.pcd [--params perception.params.yaml] [--repeat 5] [--voxel 0.005]
         [--box xmin,ymin,zmin,xmax,ymax,zmax]
         [--plane-distance 0.01] [--plane-iterations 200] [--min-height 0.005] [--max-height 0.5]
         [--cluster-tolerance 0.02] [--min-cluster 100] [--normal-radius 0.01] [--feature-radius 0.025]
--params reads the same values from the /table_segmenter and /object_describer entries of a gpipm params file
(workspace.min/max, voxel_size, plane.distance, plane.max_iterations, object.min/max_height, cluster.tolerance;
normal_radius, feature_radius); options given explicitly win. --min-cluster counts points after the voxel grid
(ours counts input points), so it is not taken from the file.
Prints one JSON object on stdout: per-stage median milliseconds, total, object count and sizes.
"""

import argparse
import json
import statistics
import sys
import time

import numpy as np
import open3d as o3d
import yaml


def timed(stages, name, fn):
    start = time.perf_counter()
    result = fn()
    stages.setdefault(name, []).append((time.perf_counter() - start) * 1000.0)
    return result


def run_once(cloud, a, stages):
    lo, hi = np.array(a.box[:3]), np.array(a.box[3:])
    box = o3d.geometry.AxisAlignedBoundingBox(lo, hi)
    cropped = timed(stages, "crop", lambda: cloud.crop(box))
    down = timed(stages, "voxel", lambda: cropped.voxel_down_sample(a.voxel) if a.voxel > 0 else cropped)
    plane, inliers = timed(stages, "plane", lambda: down.segment_plane(
        distance_threshold=a.plane_distance, ransac_n=3, num_iterations=a.plane_iterations))

    def above():
        n = np.asarray(plane[:3])
        d = plane[3]
        if d < 0:  # orient the normal towards the sensor at the origin, as ours does
            n, d = -n, -d
        pts = np.asarray(down.points)
        h = pts @ n + d
        keep = np.flatnonzero((h > a.min_height) & (h < a.max_height))
        return down.select_by_index(keep.tolist())
    objects_cloud = timed(stages, "above_plane", above)
    labels = timed(stages, "cluster", lambda: np.asarray(objects_cloud.cluster_dbscan(
        eps=a.cluster_tolerance, min_points=4)))
    clusters = []
    for k in range(labels.max() + 1 if labels.size else 0):
        idx = np.flatnonzero(labels == k)
        if len(idx) >= a.min_cluster:
            clusters.append(objects_cloud.select_by_index(idx.tolist()))

    def describe():
        features = []
        for c in clusters:
            c.estimate_normals(o3d.geometry.KDTreeSearchParamHybrid(radius=a.normal_radius, max_nn=30))
            c.orient_normals_towards_camera_location(np.zeros(3))
            f = o3d.pipelines.registration.compute_fpfh_feature(
                c, o3d.geometry.KDTreeSearchParamHybrid(radius=a.feature_radius, max_nn=100))
            features.append(np.asarray(f.data).shape[1])
        return features
    feature_counts = timed(stages, "normals_fpfh", describe)
    sizes = [list(np.round(c.get_axis_aligned_bounding_box().get_extent(), 3)) for c in clusters]
    return len(clusters), sizes, feature_counts, len(down.points)


def flatten(prefix, tree, out):
    for key, value in tree.items():
        name = prefix + key
        if isinstance(value, dict):
            flatten(name + ".", value, out)
        else:
            out[name] = value
    return out


def defaults_from(path):
    """Our parameter names mapped onto this script's options, from a gpipm params file."""
    with open(path) as f:
        doc = yaml.safe_load(f) or {}
    values = {}
    for node in ("table_segmenter", "object_describer"):
        for pattern, entry in doc.items():  # "/table_segmenter", "/**/table_segmenter", ...
            if pattern.rstrip("/").split("/")[-1] == node:
                flatten("", (entry or {}).get("ros__parameters", {}), values)
    mapping = {"voxel_size": "voxel", "plane.distance": "plane_distance", "plane.max_iterations": "plane_iterations",
               "object.min_height": "min_height", "object.max_height": "max_height",
               "cluster.tolerance": "cluster_tolerance",
               "normal_radius": "normal_radius", "feature_radius": "feature_radius"}
    out = {mapping[k]: v for k, v in values.items() if k in mapping}
    if "workspace.min" in values and "workspace.max" in values:
        out["box"] = ",".join(str(v) for v in list(values["workspace.min"]) + list(values["workspace.max"]))
    return out


def main():
    p = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    p.add_argument("scene")
    p.add_argument("--params")
    p.add_argument("--repeat", type=int, default=5)
    p.add_argument("--voxel", type=float, default=0.005)
    p.add_argument("--box", default="-1,-1,0.2,1,1,2.0")
    p.add_argument("--plane-distance", type=float, default=0.01)
    p.add_argument("--plane-iterations", type=int, default=200)
    p.add_argument("--min-height", type=float, default=0.005)
    p.add_argument("--max-height", type=float, default=0.5)
    p.add_argument("--cluster-tolerance", type=float, default=0.02)
    p.add_argument("--min-cluster", type=int, default=100)
    p.add_argument("--normal-radius", type=float, default=0.01)
    p.add_argument("--feature-radius", type=float, default=0.025)
    pre, _ = p.parse_known_args()
    if pre.params:
        p.set_defaults(**defaults_from(pre.params))
    a = p.parse_args()
    a.box = [float(v) for v in a.box.split(",")]
    if len(a.box) != 6:
        sys.exit("open3d_pipeline.py: --box needs six numbers, got %d" % len(a.box))
    cloud = o3d.io.read_point_cloud(a.scene, remove_nan_points=True, remove_infinite_points=True)
    if len(cloud.points) == 0:
        sys.exit("open3d_pipeline.py: %s has no finite points" % a.scene)
    o3d.utility.random.seed(1)
    stages = {}
    totals = []
    for i in range(a.repeat):
        before = {k: len(v) for k, v in stages.items()}
        count, sizes, features, down_points = run_once(cloud, a, stages)
        totals.append(sum(v[-1] for k, v in stages.items() if len(v) > before.get(k, 0)))
        print("  open3d run %d/%d: %d objects, %.1f ms" % (i + 1, a.repeat, count, totals[-1]), file=sys.stderr)
    print(json.dumps({
        "tool": "open3d " + o3d.__version__,
        "scene": a.scene,
        "input_points": len(cloud.points),
        "downsampled_points": down_points,
        "objects": count,
        "object_sizes": sizes,
        "fpfh_points": features,
        "stages_ms": {k: statistics.median(v) for k, v in stages.items()},
        "total_ms": statistics.median(totals),
    }))


if __name__ == "__main__":
    main()
