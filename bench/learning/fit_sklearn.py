#!/usr/bin/python3
"""scikit-learn's side of the fit benchmark: GaussianProcessClassifier (one-vs-rest, ConstantKernel * RBF,
both scales optimised per binary problem, features standardised like ours) fitted on TRAIN.csv and
evaluated on TEST.csv. Prints one line "result fit_s=... predict_s=... accuracy=... nlpp=..." on stdout.

usage: fit_sklearn.py TRAIN.csv TEST.csv [--restarts 0]
"""

import argparse
import sys
import time

import numpy as np
import sklearn
from sklearn.gaussian_process import GaussianProcessClassifier
from sklearn.gaussian_process.kernels import RBF, ConstantKernel
from sklearn.pipeline import make_pipeline
from sklearn.preprocessing import StandardScaler

MIN_PROBABILITY = 1e-15  # as kMinimumLogProbability in classification_metrics.hpp


def read(path):
    table = np.loadtxt(path, delimiter=",", skiprows=1)
    return table[:, :-1], table[:, -1].astype(int)


def main():
    parser = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    parser.add_argument("train")
    parser.add_argument("test")
    parser.add_argument("--restarts", type=int, default=0, help="n_restarts_optimizer (scikit-learn's default 0)")
    args = parser.parse_args()
    x, y = read(args.train)
    xt, yt = read(args.test)
    model = make_pipeline(StandardScaler(), GaussianProcessClassifier(
        kernel=ConstantKernel(1.0) * RBF(1.0), multi_class="one_vs_rest",
        n_restarts_optimizer=args.restarts, random_state=0))
    print("scikit-learn %s: fitting %d x %d, %d classes (one-vs-rest, %d restarts)"
          % (sklearn.__version__, x.shape[0], x.shape[1], len(np.unique(y)), args.restarts), file=sys.stderr)
    start = time.perf_counter()
    model.fit(x, y)
    fit_s = time.perf_counter() - start
    start = time.perf_counter()
    p = model.predict_proba(xt)
    predict_s = time.perf_counter() - start
    classes = list(model.classes_)
    truth = np.array([classes.index(v) for v in yt])
    accuracy = float(np.mean(np.argmax(p, axis=1) == truth))
    nlpp = float(np.mean(-np.log(np.maximum(p[np.arange(len(truth)), truth], MIN_PROBABILITY))))
    print("result fit_s=%.3f predict_s=%.3f accuracy=%.4f nlpp=%.4f" % (fit_s, predict_s, accuracy, nlpp))


if __name__ == "__main__":
    main()
