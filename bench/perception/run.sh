#!/usr/bin/env bash
# Perception benchmark: time per stage and in total for segmentation plus description of one 640x480 scene,
# median over repeated runs, ours (`gpipm segment --json`) beside the same steps in Open3D (open3d_pipeline.py:
# segment_plane, cluster_dbscan, compute_fpfh_feature) with the same parameters, at full resolution (what the
# Open3D pipeline does unless told otherwise) and on the same voxel grid as ours.
#
#   GPIPM_DATA            shared data folder (default: ../shared/data beside the workspace)
#   GPIPM_PERCEPTION_PARAMS  params file (default: the workspace's config/perception.params.yaml)
#   GPIPM_BENCH_REPEAT    runs per scene and tool (default 7 for ours, 3 for Open3D on the voxel grid, 1 at full
#                         resolution, which takes seconds)
#   GPIPM_BENCH_OUT       directory for the codebook and raw outputs (default: a new directory under /tmp)
# Needs the workspace sourced (gpipm on PATH) and Debian's python3-open3d for /usr/bin/python3.
set -u
script_dir=$(cd "$(dirname "${BASH_SOURCE[0]}")" && pwd)
ws=$(cd "$script_dir/../.." && pwd)
data=${GPIPM_DATA:-$ws/../shared/data}
params=${GPIPM_PERCEPTION_PARAMS:-$ws/config/perception.params.yaml}
repeat=${GPIPM_BENCH_REPEAT:-7}
out=${GPIPM_BENCH_OUT:-$(mktemp -d /tmp/gpipm_perception_bench.XXXXXX)}
mkdir -p "$out"
command -v gpipm >/dev/null || { echo "run.sh: gpipm not on PATH; source install/setup.bash" >&2; exit 2; }
/usr/bin/python3 -c 'import open3d' 2>/dev/null || { echo "run.sh: /usr/bin/python3 cannot import open3d; apt-get install python3-open3d" >&2; exit 2; }
scenes=("$data/scenes/pcl/table_scene_mug_stereo_textured.pcd" "$data/scenes/pcl/milk_cartoon_all_small_clorox.pcd")
for s in "${scenes[@]}" "$params"; do [[ -f "$s" ]] || { echo "run.sh: $s not found (set GPIPM_DATA / GPIPM_PERCEPTION_PARAMS)" >&2; exit 2; }; done

echo "# codebook from the two scenes and the mOSD learning scenes (not timed) -> $out/codebook.txt"
gpipm segment --learn-codebook "$out/codebook.txt" --params "$params" "${scenes[@]}" "$data"/scenes/mosd/learn*.pcd \
  > "$out/codebook.log" 2>&1 || { tail -5 "$out/codebook.log"; exit 1; }
tail -1 "$out/codebook.log"

json() { /usr/bin/python3 -c "import json,sys; d=json.load(open(sys.argv[1])); print(eval(sys.argv[2]))" "$@"; }
for scene in "${scenes[@]}"; do
  name=$(basename "$scene" .pcd)
  echo "== $name (load $(cut -d' ' -f1-3 /proc/loadavg))"
  gpipm segment "$scene" --params "$params" --codebook "$out/codebook.txt" --repeat "$repeat" --json > "$out/$name.ours.json" \
    || { echo "gpipm segment failed"; exit 1; }
  /usr/bin/python3 "$script_dir/open3d_pipeline.py" "$scene" --params "$params" --repeat 3 > "$out/$name.o3d_voxel.json" \
    2> "$out/$name.o3d_voxel.log" || { tail -3 "$out/$name.o3d_voxel.log"; exit 1; }
  /usr/bin/python3 "$script_dir/open3d_pipeline.py" "$scene" --params "$params" --voxel 0 --repeat 1 \
    > "$out/$name.o3d_full.json" 2> "$out/$name.o3d_full.log" || { tail -3 "$out/$name.o3d_full.log"; exit 1; }
  /usr/bin/python3 - "$out/$name.ours.json" "$out/$name.o3d_voxel.json" "$out/$name.o3d_full.json" <<'PY'
import json, sys
ours, vox, full = (json.load(open(p)) for p in sys.argv[1:4])
print("%-28s %10s %14s %14s" % ("stage (median ms)", "gpipm", "Open3D voxel", "Open3D full"))
for k, v in ours["stages_ms"].items():
    print("  %-26s %10.1f" % (k, v))
for k in vox["stages_ms"]:
    print("  %-26s %10s %14.1f %14.1f" % ("open3d " + k, "", vox["stages_ms"][k], full["stages_ms"][k]))
print("%-28s %10.1f %14.1f %14.1f" % ("total", ours["total_ms"], vox["total_ms"], full["total_ms"]))
print("%-28s %10s %13.1fx %13.1fx" % ("Open3D / gpipm", "", vox["total_ms"] / ours["total_ms"], full["total_ms"] / ours["total_ms"]))
print("%-28s %10d %14d %14d" % ("objects", ours["objects"], vox["objects"], full["objects"]))
print("gpipm object sizes (m): %s" % ours["object_sizes"])
print("target: gpipm < 100 ms and >= 10x faster than the Open3D pipeline: %s (full resolution), %s (voxel grid)" % (
    "met" if ours["total_ms"] < 100 and full["total_ms"] >= 10 * ours["total_ms"] else "NOT met",
    "met" if ours["total_ms"] < 100 and vox["total_ms"] >= 10 * ours["total_ms"] else "not met"))
PY
done
