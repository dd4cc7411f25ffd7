#!/usr/bin/env bash
# Cross-validated comparison of gpipm_learning's GP and SVM with scikit-learn's GaussianProcessClassifier
# (one-vs-rest) and SVC(probability=True) on iris, wine, glass and digits, all on the same folds.
# learning_compare writes the folds, evaluates ours, runs compare.py (next to this script) for scikit-learn's
# and prints one table. Arguments are passed on to learning_compare (e.g. --sets iris,wine,
# --digits-subsample 600, --work DIR); `run.sh --help` lists them.
#
#   GPIPM_LEARNING_BIN_DIR  directory holding learning_compare (default: <prefix>/lib/gpipm_learning for each
#                           prefix of CMAKE_PREFIX_PATH / COLCON_PREFIX_PATH)
#   GPIPM_DATA              shared data folder (default: ../shared/data next to the workspace)
# Needs Debian's python3-sklearn for /usr/bin/python3.
set -u

script_dir=$(cd "$(dirname "${BASH_SOURCE[0]}")" && pwd)

find_bin() {
  if [[ -n "${GPIPM_LEARNING_BIN_DIR:-}" ]]; then
    echo "$GPIPM_LEARNING_BIN_DIR/learning_compare"
    return
  fi
  local IFS=:
  for prefix in ${CMAKE_PREFIX_PATH:-} ${COLCON_PREFIX_PATH:-}; do
    for d in "$prefix/lib/gpipm_learning" "$prefix/gpipm_learning/lib/gpipm_learning"; do
      [[ -x "$d/learning_compare" ]] && { echo "$d/learning_compare"; return; }
    done
  done
}

bin=$(find_bin)
if [[ -z "$bin" || ! -x "$bin" ]]; then
  echo "run.sh: learning_compare not found; set GPIPM_LEARNING_BIN_DIR (e.g. /tmp/build-learning) or source the install" >&2
  exit 2
fi
if ! /usr/bin/python3 -c 'import sklearn' 2>/dev/null; then
  echo "run.sh: /usr/bin/python3 cannot import sklearn; install Debian's python3-sklearn" >&2
  exit 2
fi
exec "$bin" --python /usr/bin/python3 --script "$script_dir/compare.py" "$@"
