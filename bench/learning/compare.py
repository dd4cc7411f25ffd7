#!/usr/bin/python3
"""scikit-learn's side of learning_compare: GaussianProcessClassifier (one-vs-rest) and
SVC(probability=True) evaluated on the folds learning_compare wrote, printed as JSON on stdout.

usage: compare.py --name NAME --data CSV[.gz] --folds FOLDS.csv [--methods gp,svc] [--no-cache]

The fold file has the header "row,fold,label": `row` indexes the data rows of CSV, `label` is the
class index learning_compare read for that row; this script reads CSV itself and stops if its label
disagrees, so both programs are known to evaluate the same examples with the same classes.
Progress goes to stderr.

The result is cached in FOLDS.csv.sklearn.json under a hash of the fold file, the data file, the methods,
this script and the scikit-learn version, so re-running the comparison (or running this script ahead of
learning_compare, e.g. in parallel for digits) does not repeat the fits; --no-cache recomputes.
"""

import argparse
import gzip
import hashlib
import json
import os
import math
import sys
import time

import numpy as np
import sklearn
from sklearn.gaussian_process import GaussianProcessClassifier
from sklearn.gaussian_process.kernels import RBF, ConstantKernel
from sklearn.model_selection import GridSearchCV, StratifiedKFold
from sklearn.pipeline import make_pipeline
from sklearn.preprocessing import StandardScaler
from sklearn.svm import SVC

MIN_PROBABILITY = 1e-15  # as kMinimumLogProbability in classification_metrics.hpp
LABEL_COLUMNS = ("type", "label", "class", "target")


def is_number(text):
    try:
        float(text)
        return True
    except ValueError:
        return False


def read_dataset(path):
    """Features and class indices for the layouts read_csv_dataset accepts (first line decides)."""
    opener = gzip.open if path.endswith(".gz") else open
    with opener(path, "rt") as f:
        lines = [line.strip() for line in f if line.strip()]
    first = lines[0].split(",")
    # "n,d,name_0,...": scikit-learn's bundled copies, label index last.
    if len(first) >= 3 and first[0].isdigit() and first[1].isdigit() and not all(is_number(v) for v in first[2:]):
        table = np.array([[float(v) for v in line.split(",")] for line in lines[1:]])
        return table[:, :-1], table[:, -1].astype(int)
    if all(is_number(v) for v in first):
        header, body = None, lines
        label_index = len(first) - 1
    else:
        header, body = first, lines[1:]
        names = [h.strip().lower() for h in header]
        label_index = next((names.index(n) for n in LABEL_COLUMNS if n in names), len(header) - 1)
    rows = [line.split(",") for line in body]
    raw_labels = [r[label_index] for r in rows]
    features = np.array([[float(v) for i, v in enumerate(r) if i != label_index] for r in rows])
    if all(is_number(v) for v in raw_labels):
        classes = sorted(set(raw_labels), key=float)  # numbers in ascending numeric order
    else:
        classes = list(dict.fromkeys(raw_labels))  # words in order of first appearance
    index = {c: i for i, c in enumerate(classes)}
    return features, np.array([index[v] for v in raw_labels])


def read_folds(path):
    rows, folds, labels = [], [], []
    with open(path) as f:
        lines = [line.strip() for line in f if line.strip() and not line.startswith("#")]
    if lines[0] != "row,fold,label":
        sys.exit(f"{path}: expected the header 'row,fold,label', got '{lines[0]}'")
    for number, line in enumerate(lines[1:], start=2):
        try:
            r, k, y = (int(v) for v in line.split(","))
        except ValueError:
            sys.exit(f"{path}: line {number}: expected three integers, got '{line}'")
        rows.append(r)
        folds.append(k)
        labels.append(y)
    return np.array(rows), np.array(folds), np.array(labels)


def gp_ovr():
    kernel = ConstantKernel(1.0) * RBF(1.0)  # isotropic like ours; both scales optimised per binary problem
    return make_pipeline(StandardScaler(), GaussianProcessClassifier(
        kernel=kernel, multi_class="one_vs_rest", n_restarts_optimizer=2, random_state=0))


def svc_grid():
    # The same grid as SvmOptions: C = 2^-5..2^15, gamma = 2^-15..2^3, every other power, 5 inner folds.
    grid = {"svc__C": [2.0 ** e for e in range(-5, 16, 2)], "svc__gamma": [2.0 ** e for e in range(-15, 4, 2)]}
    pipe = make_pipeline(StandardScaler(), SVC(kernel="rbf", probability=True, random_state=0))
    return GridSearchCV(pipe, grid, cv=StratifiedKFold(5, shuffle=True, random_state=1), scoring="accuracy")


def expected_calibration_error(probabilities, truth, bins=10):
    confidence = probabilities.max(axis=1)
    correct = probabilities.argmax(axis=1) == truth
    which = np.minimum((confidence * bins).astype(int), bins - 1)
    ece = 0.0
    for b in range(bins):
        members = which == b
        if members.any():
            ece += members.mean() * abs(correct[members].mean() - confidence[members].mean())
    return ece


def evaluate(make_model, x, y, folds, num_classes, name, label):
    probabilities = np.zeros((len(y), num_classes))
    fold_accuracy = []
    start = time.perf_counter()
    for k in sorted(set(folds)):
        test = folds == k
        fold_start = time.perf_counter()
        model = make_model().fit(x[~test], y[~test])
        p = np.zeros((test.sum(), num_classes))
        p[:, model.classes_] = model.predict_proba(x[test])  # columns of classes seen in training
        probabilities[test] = p
        fold_accuracy.append(float((p.argmax(axis=1) == y[test]).mean()))
        print(f"    {name} {label} fold {k + 1}/{len(set(folds))}: accuracy {fold_accuracy[-1]:.4f}, "
              f"{time.perf_counter() - fold_start:.1f} s", file=sys.stderr, flush=True)
    seconds = time.perf_counter() - start
    true_p = probabilities[np.arange(len(y)), y]
    return {
        "accuracy": float((probabilities.argmax(axis=1) == y).mean()),
        "nlpp": float(-np.log(np.maximum(true_p, MIN_PROBABILITY)).mean()),
        "ece": float(expected_calibration_error(probabilities, y)),
        "seconds": seconds,
        "fold_accuracy": fold_accuracy,
    }


def cache_key(args):
    digest = hashlib.sha256()
    for path in (args.folds, args.data, os.path.abspath(__file__)):
        with open(path, "rb") as f:
            digest.update(f.read())
    digest.update(f"{args.methods} sklearn {sklearn.__version__}".encode())
    return digest.hexdigest()


def main():
    parser = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    parser.add_argument("--name", required=True)
    parser.add_argument("--data", required=True)
    parser.add_argument("--folds", required=True)
    parser.add_argument("--methods", default="gp,svc")
    parser.add_argument("--no-cache", action="store_true")
    args = parser.parse_args()

    cache_path = args.folds + ".sklearn.json"
    key = cache_key(args)
    if not args.no_cache and os.path.exists(cache_path):
        with open(cache_path) as f:
            cached = json.load(f)
        if cached.get("cache_key") == key:
            print(f"    {args.name}: scikit-learn results from {cache_path}", file=sys.stderr)
            print(json.dumps(cached["output"], allow_nan=False))
            return

    features, labels = read_dataset(args.data)
    rows, folds, fold_labels = read_folds(args.folds)
    if rows.max() >= len(labels):
        sys.exit(f"{args.folds}: row {rows.max()} is beyond the {len(labels)} rows of {args.data}")
    mismatch = np.flatnonzero(labels[rows] != fold_labels)
    if mismatch.size:
        i = mismatch[0]
        sys.exit(f"{args.folds}: row {rows[i]} has label {fold_labels[i]} there but {labels[rows[i]]} in "
                 f"{args.data} as read here; the two readers disagree")
    x, y = features[rows], labels[rows]
    num_classes = int(labels.max()) + 1

    results = {}
    methods = args.methods.split(",")
    if "gp" in methods:
        results["sklearn_gp_ovr"] = evaluate(gp_ovr, x, y, folds, num_classes, args.name, "sklearn GP (OvR)")
    if "svc" in methods:
        results["sklearn_svc"] = evaluate(svc_grid, x, y, folds, num_classes, args.name, "sklearn SVC")
    for r in results.values():
        if not all(math.isfinite(r[k]) for k in ("accuracy", "nlpp", "ece")):
            sys.exit(f"{args.name}: non-finite result {r}")
    output = {"dataset": args.name, "rows": int(len(y)), "folds": int(len(set(folds))), "results": results}
    with open(cache_path, "w") as f:
        json.dump({"cache_key": key, "output": output}, f, allow_nan=False)
    print(json.dumps(output, allow_nan=False))


if __name__ == "__main__":
    main()
